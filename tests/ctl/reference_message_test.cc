// The references wbc-ctl sends (ctl/reference_message.h): a move from the
// measured pose, a pose, posture, activation, torque limits with SRDF
// groups expanded, gains; the placeholder pose the real controller refuses
// whatever the task; finding the daemon's answer in a status.

#include "ctl/reference_message.h"

#include <cmath>
#include <memory>
#include <string>

#include <catch2/catch.hpp>

#include "controllers/config/stack_loader.h"
#include "daemon/controller.h"
#include "lcmtypes/lcm_codec.h"
#include "model/command_line.h"
#include "tests/support/coman.h"

namespace wbc::ctl {
namespace {

using R = wbc::task_reference_t;

Command Parse(const std::vector<std::string>& args) { return ParseCommandLine(args).command; }

const char* const kStack = R"(
solver_options: {back_end: active-set, control_dt: 0.001, level: velocity}
stack:
  - [left_foot]
  - [left_wrist, waist, com_xy]
  - [postural]
constraints: [joint_limits, torque_limits]
left_foot: {type: Contact, distal_link: l_sole}
left_wrist: {type: Cartesian, distal_link: l_wrist, base_link: world}
waist: {type: Cartesian, distal_link: Waist}
com_xy: {type: Com}
postural: {type: Postural, target: home}
torque_limits: {type: TorqueLimits, limits: {legs: 20}}
)";

scenario::StackNames Stack() { return scenario::ParseStackNames(kStack, "test.yaml"); }

TEST_CASE("a Cartesian task's frames come from the stack file", "[ctl]") {
  const scenario::StackNames stack = Stack();
  const auto wrist = CartesianFrames(stack, "left_wrist");
  REQUIRE(wrist);
  CHECK(wrist->distal == "l_wrist");
  CHECK(wrist->base == "world");
  const auto waist = CartesianFrames(stack, "waist");
  REQUIRE(waist);
  CHECK(waist->base == "world");  // no base_link
  CHECK_FALSE(CartesianFrames(stack, "postural"));  // not Cartesian
  CHECK_FALSE(CartesianFrames(stack, "left_foot"));  // a Contact
  CHECK_FALSE(CartesianFrames(stack, "no_such_task"));
}

TEST_CASE("move: a trajectory to the measured pose plus the displacement", "[ctl]") {
  Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();
  measured.translation() << 0.2, 0.15, 0.8;
  const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  measured.linear() = q.toRotationMatrix();
  ReferenceInputs in;
  in.utime = 1234567;
  in.measured_pose = &measured;

  const R r = BuildReference(Parse({"move", "left_wrist", "0", "0.01", "-0.1", "--duration", "2"}), in);
  CHECK(r.utime == 1234567);
  CHECK(r.task == "left_wrist");
  CHECK(r.kind == R::KIND_TRAJECTORY);
  CHECK(r.position[0] == Approx(0.2));
  CHECK(r.position[1] == Approx(0.16));
  CHECK(r.position[2] == Approx(0.7));
  // The measured orientation (up to the quaternion's sign).
  const Eigen::Quaterniond sent(r.orientation[0], r.orientation[1], r.orientation[2], r.orientation[3]);
  CHECK(sent.angularDistance(q) < 1e-9);
  CHECK(r.duration_s == 2.0);
  CHECK(r.profile == R::PROFILE_MINIMUM_JERK);
  CHECK(r.num_joints == 0);
  CHECK(lcmtypes::ArraySizeError(r) == nullptr);

  const R linear = BuildReference(Parse({"move", "left_wrist", "0", "0", "0", "--profile", "linear"}), in);
  CHECK(linear.profile == R::PROFILE_LINEAR);
  CHECK(linear.duration_s == 1.0);
}

TEST_CASE("pose: the given orientation, or the measured one", "[ctl]") {
  Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();
  measured.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  measured.translation() << 1, 2, 3;
  ReferenceInputs in;
  in.measured_pose = &measured;
  const R kept = BuildReference(Parse({"pose", "left_wrist", "0.3", "0.2", "0.9"}), in);
  CHECK(kept.kind == R::KIND_POSE);
  CHECK(kept.position[0] == 0.3);  // absolute, not relative
  CHECK(kept.position[2] == 0.9);
  CHECK(kept.orientation[0] == Approx(std::cos(0.25)));
  CHECK(kept.orientation[3] == Approx(std::sin(0.25)));

  ReferenceInputs none;  // given: no measured pose needed
  const R given = BuildReference(Parse({"pose", "left_wrist", "0.3", "0.2", "0.9", "0", "0", "0", "1"}), none);
  CHECK(given.orientation[0] == 0.0);
  CHECK(given.orientation[3] == 1.0);
  CHECK(NeedsMeasuredPose(Parse({"pose", "left_wrist", "0.3", "0.2", "0.9"})));
  CHECK_FALSE(NeedsMeasuredPose(Parse({"pose", "left_wrist", "0.3", "0.2", "0.9", "1", "0", "0", "0"})));
  CHECK(NeedsMeasuredPose(Parse({"move", "left_wrist", "0", "0", "0"})));
  CHECK_FALSE(NeedsMeasuredPose(Parse({"gains", "left_wrist", "0.1", "1"})));
}

TEST_CASE("without a measured pose a move carries a pose wbcd refuses whatever the task",
          "[ctl]") {
  ReferenceInputs none;
  const R placeholder = BuildReference(Parse({"move", "left_wrist", "0", "0", "-0.1"}), none);
  for (const double q : placeholder.orientation) CHECK(q == 0.0);

  // The real controller: the name first, then the task's type, then the pose.
  auto robot = test::LoadComan(false);
  auto stack = controllers::LoadStack(test::SourcePath("controllers/config/coman_squat.yaml"), *robot);
  daemon::Controller controller(std::move(robot), std::move(stack));
  struct Case {
    const char* task;
    const char* reason;
  };
  for (const Case& c : {Case{"no_such_task", "no task or constraint named 'no_such_task'"},
                        Case{"postural", "not a Cartesian task"},
                        Case{"torque_limits", "not a Cartesian task"},
                        // A Cartesian task of the daemon that the stack file
                        // given to wbc-ctl did not know: refused, not moved.
                        Case{"left_wrist", "orientation a unit quaternion"}}) {
    INFO(c.task);
    Command move = Parse({"move", c.task, "0", "0", "-0.1"});
    const R r = BuildReference(move, none);
    CHECK_THAT(controller.ApplyReference(r, 0.0), Catch::Contains(c.reason));
    Command pose = Parse({"pose", c.task, "0.3", "0.2", "0.9"});
    CHECK_THAT(controller.ApplyReference(BuildReference(pose, none), 0.0), Catch::Contains(c.reason));
  }
}

TEST_CASE("posture, activate, gains", "[ctl]") {
  const ReferenceInputs in;
  const R posture = BuildReference(Parse({"posture", "postural", "LWrj2=0.3", "RElbj=-0.5"}), in);
  CHECK(posture.kind == R::KIND_POSTURE);
  CHECK(posture.task == "postural");
  CHECK(posture.num_joints == 2);
  CHECK(posture.joint_name == std::vector<std::string>{"LWrj2", "RElbj"});
  CHECK(posture.value == std::vector<double>{0.3, -0.5});
  CHECK(lcmtypes::ArraySizeError(posture) == nullptr);

  const R off = BuildReference(Parse({"activate", "torque_limits", "off"}), in);
  CHECK(off.kind == R::KIND_ACTIVATION);
  CHECK(off.task == "torque_limits");
  CHECK_FALSE(off.active);
  CHECK(BuildReference(Parse({"activate", "com_xy", "on"}), in).active);

  const R gains = BuildReference(Parse({"gains", "left_wrist", "0.1", "2.5"}), in);
  CHECK(gains.kind == R::KIND_GAINS);
  CHECK(gains.lambda == 0.1);
  CHECK(gains.weight == 2.5);
}

TEST_CASE("limit: the stack file's constraint by default, SRDF groups expanded", "[ctl]") {
  const scenario::StackNames stack = Stack();
  CHECK(TorqueLimitConstraint(Parse({"limit", "legs=15"}), stack) == "torque_limits");
  CHECK(TorqueLimitConstraint(Parse({"limit", "mine", "legs=15"}), stack) == "mine");
  const scenario::StackNames none = scenario::ParseStackNames(
      "stack: [[postural]]\npostural: {type: Postural}\n", "none.yaml");
  CHECK_THROWS_WITH(TorqueLimitConstraint(Parse({"limit", "legs=15"}), none),
                    "limit: name the constraint: none.yaml has 0 TorqueLimits constraints");
  CHECK_THROWS_AS(TorqueLimitConstraint(Parse({"limit", "legs=15"}), none), model::UsageError);

  const model::RobotDescription robot =
      model::LoadRobotDescription(test::SourcePath("model/coman/coman.urdf"),
                                  test::SourcePath("model/coman/coman.srdf"));
  ReferenceInputs in;
  in.constraint = "torque_limits";
  in.groups = &robot.groups;
  const R r = BuildReference(Parse({"limit", "left_leg=15", "LKneeSag=12", "Nope=3"}), in);
  CHECK(r.kind == R::KIND_TORQUE_LIMIT);
  CHECK(r.task == "torque_limits");
  const std::vector<std::string>& leg = robot.GroupJoints("left_leg");
  REQUIRE(r.num_joints == static_cast<int>(leg.size()) + 2);
  CHECK(std::vector<std::string>(r.joint_name.begin(), r.joint_name.begin() + leg.size()) == leg);
  for (std::size_t i = 0; i < leg.size(); ++i) CHECK(r.value[i] == 15.0);
  CHECK(r.joint_name[leg.size()] == "LKneeSag");  // in the order given: the later wins
  CHECK(r.value[leg.size()] == 12.0);
  CHECK(r.joint_name.back() == "Nope");  // the daemon judges names
  CHECK(lcmtypes::ArraySizeError(r) == nullptr);
  CHECK(ExpandGroups({{"legs", 20.0}}, robot.groups).size() == robot.GroupJoints("legs").size());
}

TEST_CASE("the answer is the status's acknowledgement of that utime and task", "[ctl]") {
  wbc::controller_status_t s{};
  CHECK_FALSE(FindAnswer(s, 5, "left_wrist"));
  s.num_references = 3;
  s.reference_utime = {5, 5, 6};
  s.reference_task = {"right_wrist", "left_wrist", "left_wrist"};
  s.reference_accepted = {1, 0, 1};
  s.reference_error = {"", "no task or constraint named 'left_wrist'", ""};
  const auto answer = FindAnswer(s, 5, "left_wrist");
  REQUIRE(answer);
  CHECK_FALSE(answer->accepted);
  CHECK(answer->error == "no task or constraint named 'left_wrist'");
  REQUIRE(FindAnswer(s, 6, "left_wrist"));
  CHECK(FindAnswer(s, 6, "left_wrist")->accepted);
  CHECK_FALSE(FindAnswer(s, 6, "right_wrist"));
  CHECK_FALSE(FindAnswer(s, 7, "left_wrist"));
  // A status whose arrays do not match its count is read as far as they go.
  s.reference_error.pop_back();
  CHECK_FALSE(FindAnswer(s, 6, "left_wrist"));
  s.num_references = 99;
  CHECK(FindAnswer(s, 5, "right_wrist"));
}

}  // namespace
}  // namespace wbc::ctl
