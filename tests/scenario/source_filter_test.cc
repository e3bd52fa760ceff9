// SourceFilter on its own (no network): states of another session, forged
// continuations of the trusted one, statuses of another sender or for no
// state taken, and attach mode's following of the first ids heard.

#include <catch2/catch.hpp>

#include "scenario/source_filter.h"
#include "tests/support/coman.h"

namespace wbc::scenario {
namespace {

constexpr int64_t kSession = 0x5e55, kSender = 0x5e4d;

// The robot at `home`, still: seq, utime (us) and session as given.
wbc::robot_state_t Home(const model::RobotModel& robot, int64_t session, int64_t seq, int64_t utime) {
  const Eigen::VectorXd q = robot.Keyframe("home");
  wbc::robot_state_t s{};
  s.session = session;
  s.seq = seq;
  s.utime = utime;
  s.num_joints = robot.num_joints();
  s.joint_name = robot.joint_names();
  for (int j = 0; j < robot.num_joints(); ++j) {
    s.q.push_back(q[robot.qpos_address(j)]);
    s.qd.push_back(0.0);
    s.tau.push_back(0.0);
  }
  for (int i = 0; i < 3; ++i) s.base_position[i] = q[i];
  for (int i = 0; i < 4; ++i) s.base_orientation[i] = q[3 + i];
  return s;
}

wbc::controller_status_t Status(int64_t sender, int64_t state_seq) {
  wbc::controller_status_t s{};
  s.sender = sender;
  s.state_seq = state_seq;
  return s;
}

std::string Kind(const char* kind) { return kind ? kind : "taken"; }

TEST_CASE("SourceFilter: only the robot side's session, continuing its stream, is taken") {
  auto robot = test::LoadComan();
  SourceFilter filter(*robot, kSession, kSender);
  std::string why;
  CHECK(Kind(filter.JudgeState(Home(*robot, kSession, 1, 1000), 0.0, &why)) == "taken");
  CHECK(Kind(filter.JudgeState(Home(*robot, kSession, 2, 2000), 0.0, &why)) == "taken");

  CHECK(Kind(filter.JudgeState(Home(*robot, 77, 3, 3000), 0.0, &why)) == "other_session");
  CHECK_THAT(why, Catch::Contains("session 77") && Catch::Contains(std::to_string(kSession)));
  // Copies of the real stream: an absurd leap, an echo, an old utime.
  CHECK(Kind(filter.JudgeState(Home(*robot, kSession, 3, 2000 + 1000000000), 0.0, &why)) == "utime_leap");
  CHECK(Kind(filter.JudgeState(Home(*robot, kSession, 2, 3000), 0.0, &why)) == "seq_not_growing");
  CHECK(Kind(filter.JudgeState(Home(*robot, kSession, 3, 2000), 0.0, &why)) == "utime_not_growing");
  wbc::robot_state_t jumped = Home(*robot, kSession, 3, 3000);
  jumped.base_position[0] += 1.0;
  CHECK(Kind(filter.JudgeState(jumped, 0.0, &why)) == "base_jump");
  wbc::robot_state_t reordered = Home(*robot, kSession, 3, 3000);
  std::swap(reordered.joint_name[0], reordered.joint_name[1]);
  CHECK(Kind(filter.JudgeState(reordered, 0.0, &why)) == "malformed");
  CHECK_THAT(why, Catch::Contains("joint order"));
  // None of them moved the stream on: the real next state is taken.
  CHECK(Kind(filter.JudgeState(Home(*robot, kSession, 3, 3000), 0.0, &why)) == "taken");
  CHECK(filter.session() == kSession);
}

TEST_CASE("SourceFilter: after a silence of kResumeAfterS the stream may leap in time") {
  auto robot = test::LoadComan();
  SourceFilter filter(*robot, kSession, kSender);
  std::string why;
  REQUIRE(filter.JudgeState(Home(*robot, kSession, 1, 1000), 10.0, &why) == nullptr);
  const double soon = 10.0 + 0.5 * SourceFilter::kResumeAfterS;
  CHECK(Kind(filter.JudgeState(Home(*robot, kSession, 2, 5000000), soon, &why)) == "utime_leap");
  const double later = 10.0 + 1.5 * SourceFilter::kResumeAfterS;
  CHECK(Kind(filter.JudgeState(Home(*robot, kSession, 2, 5000000), later, &why)) == "taken");
  CHECK(Kind(filter.JudgeState(Home(*robot, kSession, 3, 9000000), later, &why)) == "utime_leap");
}

TEST_CASE("SourceFilter: only the daemon's statuses for states taken are taken") {
  auto robot = test::LoadComan();
  SourceFilter filter(*robot, kSession, kSender);
  std::string why;
  CHECK(Kind(filter.JudgeStatus(Status(kSender, 1), true, &why)) == "taken");
  CHECK(Kind(filter.JudgeStatus(Status(99, 1), true, &why)) == "other_sender");
  CHECK_THAT(why, Catch::Contains("sender 99") && Catch::Contains(std::to_string(kSender)));
  CHECK(Kind(filter.JudgeStatus(Status(kSender, 12345), false, &why)) == "answers_no_state");
  CHECK(filter.sender() == kSender);
}

TEST_CASE("SourceFilter: a second status for a state already answered is ignored") {
  // A mutated copy of the daemon's status (its sender, the same state_seq)
  // comes after the real one: it must not replace it.
  auto robot = test::LoadComan();
  SourceFilter filter(*robot, kSession, kSender);
  std::string why;
  CHECK(Kind(filter.JudgeStatus(Status(kSender, 1), true, false, &why)) == "taken");
  CHECK(Kind(filter.JudgeStatus(Status(kSender, 1), true, true, &why)) == "duplicate_answer");
  CHECK_THAT(why, Catch::Contains("state seq 1"));
}

TEST_CASE("SourceFilter: attached, it follows the first session and sender heard") {
  auto robot = test::LoadComan();
  SourceFilter filter(*robot, 0, 0);
  std::string why;
  CHECK_FALSE(filter.knows_session());
  CHECK_FALSE(filter.knows_sender());
  // A malformed first state sets nothing; the first taken one does.
  wbc::robot_state_t short_state = Home(*robot, 5, 1, 1000);
  short_state.num_joints = 3;
  CHECK(Kind(filter.JudgeState(short_state, 0.0, &why)) == "malformed");
  CHECK_FALSE(filter.knows_session());
  CHECK(Kind(filter.JudgeState(Home(*robot, 6, 1, 1000), 0.0, &why)) == "taken");
  CHECK(filter.session() == 6);
  CHECK(Kind(filter.JudgeState(Home(*robot, 5, 2, 2000), 0.0, &why)) == "other_session");
  // A status for no state taken sets no sender; the first for one does.
  CHECK(Kind(filter.JudgeStatus(Status(8, 1000), false, &why)) == "answers_no_state");
  CHECK_FALSE(filter.knows_sender());
  CHECK(Kind(filter.JudgeStatus(Status(9, 1), true, &why)) == "taken");
  CHECK(filter.knows_sender());
  CHECK(filter.sender() == 9);
  CHECK(Kind(filter.JudgeStatus(Status(8, 1), true, &why)) == "other_sender");
}

}  // namespace
}  // namespace wbc::scenario
