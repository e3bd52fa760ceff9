// Controller: one tick per measured state, on the shipped squat stack.

#include "daemon/controller.h"

#include <cmath>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "controllers/constraints/torque_limits.h"
#include "controllers/tasks/cartesian_task.h"
#include "tests/daemon/standing_controller.h"
#include "tests/support/coman.h"

namespace wbc::daemon {
namespace {

// A 0.5 s straight-line trajectory of the left wrist `dz_m` down from where
// it is (world-aligned orientation).
wbc::task_reference_t LeftWristDown(const model::RobotModel& robot, double dz_m) {
  wbc::task_reference_t ref{};
  ref.task = "left_wrist";
  ref.kind = wbc::task_reference_t::KIND_TRAJECTORY;
  const Eigen::Isometry3d X = robot.FramePose(robot.FrameIndex("l_wrist"));
  ref.position[0] = X.translation().x();
  ref.position[1] = X.translation().y();
  ref.position[2] = X.translation().z() - dz_m;
  ref.orientation[0] = 1.0;
  ref.duration_s = 0.5;
  return ref;
}

TEST_CASE("at home with nothing to do the command holds the measured posture", "[daemon]") {
  StandingController f;
  for (int tick = 0; tick < 5; ++tick) {
    f.state.utime = 1000 * tick;
    f.state.seq = tick;
    f.controller->Tick(f.state, f.command, f.status);
    INFO("fault: " << f.status.fault);
    REQUIRE(f.command.mode == wbc::joint_command_t::MODE_TRACK);
  }
  const model::RobotModel& robot = f.controller->robot();
  for (int j = 0; j < robot.num_joints(); ++j) {
    CHECK(std::abs(f.command.q_ref[j] - f.state.q[robot.qpos_address(j)]) < 1e-3);
    CHECK(std::abs(f.command.qd_ref[j]) < 0.05);
  }
  CHECK(f.command.state_seq == 4);
  CHECK(f.status.num_levels == 3);
  for (int k = 0; k < f.status.num_levels; ++k) {
    CHECK(f.status.level_status[k] == wbc::controller_status_t::STATUS_SOLVED);
  }
  WARN("tick " << f.status.tick_time_us << " us, levels " << f.status.level_time_us[0] << " "
               << f.status.level_time_us[1] << " " << f.status.level_time_us[2]);
}

TEST_CASE("a trajectory reference moves the wrist target and the command follows", "[daemon]") {
  StandingController f;
  f.controller->Tick(f.state, f.command, f.status);
  const model::RobotModel& robot = f.controller->robot();
  REQUIRE(f.controller->ApplyReference(LeftWristDown(robot, 0.05), 0.0).empty());
  f.state.utime = 100000;
  f.controller->Tick(f.state, f.command, f.status);
  CHECK(f.command.mode == wbc::joint_command_t::MODE_TRACK);
  const int knee = robot.description().JointIndex("LKneeSag");
  CHECK(f.command.qd_ref[knee] > 0.0);  // bending the knee to lower the hand
}

TEST_CASE("open loop, the model runs at the last command's velocity, not the measured one",
          "[daemon]") {
  StandingController f;
  f.controller->Tick(f.state, f.command, f.status);
  const model::RobotModel& robot = f.controller->robot();
  CHECK(robot.v().isZero());  // nothing commanded yet
  REQUIRE(f.controller->ApplyReference(LeftWristDown(robot, 0.05), 0.0).empty());
  f.state.utime = 100000;
  f.controller->Tick(f.state, f.command, f.status);
  REQUIRE(f.command.mode == wbc::joint_command_t::MODE_TRACK);
  f.state.v.setConstant(0.3);  // a measured velocity the model must not see
  f.state.utime = 101000;
  f.controller->Tick(f.state, f.command, f.status);
  // The model of the last tick was evaluated at the previous command's qd*.
  const int knee = robot.description().JointIndex("LKneeSag");
  CHECK(robot.v()[robot.dof_address(knee)] > 0.0);
  CHECK(std::abs(robot.v()[robot.dof_address(knee)] - 0.3) > 1e-3);
}

TEST_CASE("consecutive trajectories hand over with no zero-velocity tick", "[daemon]") {
  // The squat's down-then-up, shortened to 30 ms each way: the second
  // reference is applied at the tick the first ends, as wbcd handles
  // wbc-scenario's next step (lockstep: before the next state).
  StandingController f;
  auto* wrist = dynamic_cast<controllers::CartesianTask*>(
      f.controller->stack().stack->FindTask("left_wrist"));
  REQUIRE(wrist != nullptr);
  const model::RobotModel& robot = f.controller->robot();
  f.state.utime = 1000000;  // 1 s
  f.controller->Tick(f.state, f.command, f.status);
  wbc::task_reference_t down = LeftWristDown(robot, 0.01);
  down.duration_s = 0.03;
  const double z0 = down.position[2] + 0.01;
  REQUIRE(f.controller->ApplyReference(down, f.state.utime * 1e-6).empty());
  wbc::task_reference_t up = down;
  up.position[2] = z0;
  std::vector<double> vz, z;
  for (int tick = 1; tick <= 62; ++tick) {
    f.state.utime += 1000;
    f.state.seq = tick;
    f.controller->Tick(f.state, f.command, f.status);
    INFO("tick " << tick << ": " << f.status.fault);
    REQUIRE(f.command.mode == wbc::joint_command_t::MODE_TRACK);
    vz.push_back(wrist->feedforward()[2]);  // the twist this tick used
    z.push_back(wrist->target().translation().z());
    if (tick == 30) REQUIRE(f.controller->ApplyReference(up, f.state.utime * 1e-6).empty());
  }
  const double v = 0.01 / 0.03;
  for (int k = 0; k < 30; ++k) CHECK(vz[k] == Approx(-v));  // ticks 1..30, the end's too
  for (int k = 30; k < 60; ++k) CHECK(vz[k] == Approx(v));  // straight on, no zero tick
  CHECK(vz[60] == 0.0);  // the tick after the end of the way up holds
  CHECK(vz[61] == 0.0);
  CHECK(z[29] == Approx(z0 - 0.01));  // the bottom at tick 30
  for (std::size_t k = 1; k < z.size(); ++k) CHECK(std::abs(z[k] - z[k - 1]) <= v * 0.001 + 1e-9);
  CHECK(z.back() == Approx(z0));
}

TEST_CASE("a minimum-jerk trajectory reaches the task with its twist", "[daemon]") {
  StandingController f;
  auto* wrist = dynamic_cast<controllers::CartesianTask*>(
      f.controller->stack().stack->FindTask("left_wrist"));
  REQUIRE(wrist != nullptr);
  f.controller->Tick(f.state, f.command, f.status);
  wbc::task_reference_t ref = LeftWristDown(f.controller->robot(), 0.01);
  ref.duration_s = 0.02;
  ref.profile = wbc::task_reference_t::PROFILE_MINIMUM_JERK;
  const double z0 = ref.position[2] + 0.01;
  REQUIRE(f.controller->ApplyReference(ref, 0.0).empty());
  for (int tick = 1; tick <= 21; ++tick) {
    f.state.utime = 1000 * tick;
    f.controller->Tick(f.state, f.command, f.status);
    const double tau = tick / 20.0;
    const double s = std::min(1.0, tau * tau * tau * (10 - 15 * tau + 6 * tau * tau));
    const double ds = tau <= 1.0 ? 30 * tau * tau * (1 - tau) * (1 - tau) / 0.02 : 0.0;
    INFO("tick " << tick);
    CHECK(wrist->target().translation().z() == Approx(z0 - 0.01 * s));
    CHECK(wrist->feedforward()[2] == Approx(-0.01 * ds).margin(1e-12));
  }
}

TEST_CASE("bad references are refused with a reason", "[daemon]") {
  StandingController f;
  wbc::task_reference_t ref{};
  ref.task = "no_such_task";
  ref.kind = wbc::task_reference_t::KIND_POSE;
  ref.orientation[0] = 1.0;
  CHECK_THAT(f.controller->ApplyReference(ref, 0.0), Catch::Contains("no task or constraint"));
  ref.task = "postural";
  CHECK_THAT(f.controller->ApplyReference(ref, 0.0), Catch::Contains("not a Cartesian task"));
  ref.task = "left_wrist";
  ref.position[0] = std::nan("");
  CHECK_THAT(f.controller->ApplyReference(ref, 0.0), Catch::Contains("finite"));
  ref.position[0] = 0.1;
  ref.kind = wbc::task_reference_t::KIND_TRAJECTORY;
  ref.duration_s = 1.0;
  ref.profile = 7;
  const std::string refused = f.controller->ApplyReference(ref, 0.0);
  CHECK_THAT(refused, Catch::Contains("unknown profile 7"));
  CHECK_THAT(refused, Catch::Contains("PROFILE_MINIMUM_JERK (1)"));
  CHECK(refused.find('\n') == std::string::npos);
  ref.kind = wbc::task_reference_t::KIND_POSE;  // reads no profile
  f.controller->Tick(f.state, f.command, f.status);  // a target needs the robot's pose
  const model::RobotModel& robot = f.controller->robot();
  const Eigen::Vector3d p = robot.FramePose(robot.FrameIndex("l_wrist")).translation();
  for (int i = 0; i < 3; ++i) ref.position[i] = p[i];
  CHECK(f.controller->ApplyReference(ref, 0.0).empty());
  ref.task = "torque_limits";
  ref.kind = wbc::task_reference_t::KIND_TORQUE_LIMIT;
  ref.num_joints = 1;
  ref.joint_name = {"LKneeSag"};
  ref.value = {-3.0};
  CHECK_THAT(f.controller->ApplyReference(ref, 0.0), Catch::Contains("must be > 0"));
}

TEST_CASE("a state without the wrenches the torque limits need gives a hold", "[daemon]") {
  StandingController f;
  f.controller->Tick(f.state, f.command, f.status);
  f.state.wrenches.pop_back();
  f.state.utime = 1000;
  f.controller->Tick(f.state, f.command, f.status);
  CHECK(f.command.mode == wbc::joint_command_t::MODE_HOLD);
  CHECK_THAT(f.status.fault, Catch::Contains("force/torque"));
}

}  // namespace
}  // namespace wbc::daemon
