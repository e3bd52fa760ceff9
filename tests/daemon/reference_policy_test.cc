// The stack file's `references` bounds, through the controller that applies
// them: what a reference may ask is refused with a reason when it is out of
// bounds, and applied when it is inside.

#include "daemon/reference_policy.h"

#include <catch2/catch.hpp>

#include "controllers/tasks/cartesian_task.h"
#include "tests/daemon/standing_controller.h"

namespace wbc::daemon {
namespace {

using R = wbc::task_reference_t;

// A pose of `task`'s distal frame `offset` from where it is (world).
R PoseOffset(const Controller& c, const std::string& task, const std::string& frame,
             const Eigen::Vector3d& offset) {
  R ref{};
  ref.task = task;
  ref.kind = R::KIND_POSE;
  const model::RobotModel& robot = c.robot();
  const Eigen::Vector3d p = robot.FramePose(robot.FrameIndex(frame)).translation() + offset;
  for (int i = 0; i < 3; ++i) ref.position[i] = p[i];
  ref.orientation[0] = 1.0;
  return ref;
}

R Activation(const std::string& name, bool active) {
  R ref{};
  ref.task = name;
  ref.kind = R::KIND_ACTIVATION;
  ref.active = active;
  return ref;
}

R Gains(const std::string& task, double lambda, double weight) {
  R ref{};
  ref.task = task;
  ref.kind = R::KIND_GAINS;
  ref.lambda = lambda;
  ref.weight = weight;
  return ref;
}

R TorqueLimit(const std::string& joint_or_group, double tau) {
  R ref{};
  ref.task = "torque_limits";
  ref.kind = R::KIND_TORQUE_LIMIT;
  ref.num_joints = 1;
  ref.joint_name = {joint_or_group};
  ref.value = {tau};
  return ref;
}

TEST_CASE("a hand target is refused before the robot's pose is known, then bounded by step and reach",
          "[reference_policy]") {
  StandingController f;
  Controller& c = *f.controller;
  CHECK_THAT(c.ApplyReference(PoseOffset(c, "left_wrist", "l_wrist", {0, 0, -0.05}), 0.0),
             Catch::Contains("no state of this session"));
  c.Tick(f.state, f.command, f.status);
  // Within 0.5 m of where it is and within reach: taken.
  CHECK(c.ApplyReference(PoseOffset(c, "left_wrist", "l_wrist", {0, 0, -0.18}), 0.0).empty());
  CHECK(c.ApplyReference(PoseOffset(c, "left_wrist", "l_wrist", {0.3, 0.2, 0.3}), 0.0).empty());
  // 1 m away, in any direction: refused, the target unchanged.
  const auto* task = c.stack().task<controllers::CartesianTask>("left_wrist");
  const Eigen::Vector3d before = task->target().translation();
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 0, 1)}) {
    const std::string refused = c.ApplyReference(PoseOffset(c, "left_wrist", "l_wrist", d), 0.0);
    CHECK_THAT(refused, Catch::Contains("max_target_step_m"));
  }
  CHECK((task->target().translation() - before).norm() == 0.0);
  // An orientation-only task's position is not a target.
  CHECK(c.ApplyReference(PoseOffset(c, "waist_orientation", "Waist", {5, 5, 5}), 0.0).empty());
}

TEST_CASE("reach: a target the feet cannot reach is refused even in small steps", "[reference_policy]") {
  StandingController f(false, "references: {max_target_step_m: 10}\n");
  Controller& c = *f.controller;
  c.Tick(f.state, f.command, f.status);
  const std::string refused = c.ApplyReference(PoseOffset(c, "left_wrist", "l_wrist", {0, 0, 1.0}), 0.0);
  CHECK_THAT(refused, Catch::Contains("beyond the chain's reach"));
  CHECK_THAT(refused, Catch::Contains("_sole"));
  CHECK(c.ApplyReference(PoseOffset(c, "left_wrist", "l_wrist", {0, 0, 0.5}), 0.0).empty());
}

TEST_CASE("contacts and the torque constraint are switched off only when the stack file allows it",
          "[reference_policy]") {
  SECTION("refused by default; switching on and other constraints are free") {
    StandingController f;
    Controller& c = *f.controller;
    CHECK_THAT(c.ApplyReference(Activation("left_foot", false), 0.0), Catch::Contains("may_deactivate"));
    CHECK_THAT(c.ApplyReference(Activation("torque_limits", false), 0.0), Catch::Contains("TorqueLimits"));
    CHECK(c.stack().task<controllers::Task>("left_foot")->config().active);
    CHECK(c.stack().torque_limits->active());
    CHECK(c.ApplyReference(Activation("torque_limits", true), 0.0).empty());
    CHECK(c.ApplyReference(Activation("com_xy", false), 0.0).empty());
    CHECK(c.ApplyReference(Activation("self_collision", false), 0.0).empty());
  }
  SECTION("allowed for the names may_deactivate lists") {
    StandingController f(false, "references: {may_deactivate: [torque_limits]}\n");
    Controller& c = *f.controller;
    CHECK(c.ApplyReference(Activation("torque_limits", false), 0.0).empty());
    CHECK_FALSE(c.stack().torque_limits->active());
    CHECK_THAT(c.ApplyReference(Activation("right_foot", false), 0.0), Catch::Contains("may_deactivate"));
  }
  SECTION("may_deactivate names only Contact tasks and TorqueLimits constraints") {
    auto robot = test::LoadComan(false);
    CHECK_THROWS_WITH(controllers::LoadStackFromString("extends: coman_squat.yaml\nreferences: {may_deactivate: [com_xy]}\n",
                                                       test::SourcePath("controllers/config/overlay.yaml"), *robot),
                      Catch::Contains("references.may_deactivate[0]: 'com_xy' is neither a Contact task"));
  }
}

TEST_CASE("gains, torque limits and posture targets within their configured ranges", "[reference_policy]") {
  StandingController f(false, "references: {lambda: [0.01, 0.2], weight_ratio: 10, min_torque_limit_nm: 5}\n");
  Controller& c = *f.controller;
  CHECK(c.ApplyReference(Gains("left_wrist", 0.1, 5.0), 0.0).empty());
  CHECK_THAT(c.ApplyReference(Gains("left_wrist", 0.5, 1.0), 0.0), Catch::Contains("lambda 0.5 outside [0.01, 0.2]"));
  CHECK_THAT(c.ApplyReference(Gains("left_wrist", 0.1, 1e6), 0.0), Catch::Contains("weight_ratio"));
  CHECK_THAT(c.ApplyReference(Gains("left_wrist", 0.1, 0.01), 0.0), Catch::Contains("weight_ratio"));
  CHECK(c.stack().task<controllers::Task>("left_wrist")->config().lambda == 0.1);

  CHECK(c.ApplyReference(TorqueLimit("legs", 20.0), 0.0).empty());
  CHECK_THAT(c.ApplyReference(TorqueLimit("LKneeSag", 2.0), 0.0), Catch::Contains("outside [5, "));
  // Above the joint's effort (COMAN's knees: 50 N m), alone or in a group.
  CHECK_THAT(c.ApplyReference(TorqueLimit("LKneeSag", 500.0), 0.0), Catch::Contains("the joint's effort"));
  CHECK_THAT(c.ApplyReference(TorqueLimit("legs", 500.0), 0.0), Catch::Contains("the joint's effort"));
  // A stack may let a limit go beyond the effort (no row can bind there).
  StandingController loose(false, "references: {max_torque_limit_factor: 100}\n");
  CHECK(loose.controller->ApplyReference(TorqueLimit("arms", 500.0), 0.0).empty());

  R posture{};
  posture.task = "postural";
  posture.kind = R::KIND_POSTURE;
  posture.num_joints = 1;
  posture.joint_name = {"LKneeSag"};
  posture.value = {0.5};
  CHECK(c.ApplyReference(posture, 0.0).empty());
  posture.value = {10.0};
  CHECK_THAT(c.ApplyReference(posture, 0.0), Catch::Contains("outside its limits"));
}

}  // namespace
}  // namespace wbc::daemon
