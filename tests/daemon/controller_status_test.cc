// What wbcd's status says about the torque constraint, in the closed loop
// with wbc-sim's physics (tests/support/sim_loop.h): limits and bounds in
// force, each joint's rows, relaxation and faults, the trajectory governor,
// the constraints' binding rows and the tasks' errors.

#include "daemon/controller.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "controllers/constraints/torque_limits.h"
#include "controllers/tasks/cartesian_task.h"
#include "tests/support/sim_loop.h"

namespace wbc::daemon {
namespace {

using S = wbc::controller_status_t;
constexpr const char* kSquat = "controllers/config/coman_squat.yaml";

int Joint(const test::SimLoop& loop, const char* name) {
  return loop.controller->robot().description().JointIndex(name);
}

wbc::task_reference_t TorqueLimit(const std::string& joint, double value) {
  wbc::task_reference_t ref{};
  ref.task = "torque_limits";
  ref.kind = wbc::task_reference_t::KIND_TORQUE_LIMIT;
  ref.num_joints = 1;
  ref.joint_name = {joint};
  ref.value = {value};
  return ref;
}

// The left wrist's target moved by d (world, m) over duration_s.
wbc::task_reference_t MoveLeftWrist(const test::SimLoop& loop, const Eigen::Vector3d& d,
                                    double duration_s) {
  const auto* wrist = loop.controller->stack().task<controllers::CartesianTask>("left_wrist");
  const Eigen::Isometry3d X = wrist->has_target() ? wrist->target() : wrist->pose();
  wbc::task_reference_t ref{};
  ref.task = "left_wrist";
  ref.kind = wbc::task_reference_t::KIND_TRAJECTORY;
  for (int i = 0; i < 3; ++i) ref.position[i] = X.translation()[i] + d[i];
  const Eigen::Quaterniond quat(X.linear());
  ref.orientation[0] = quat.w();
  ref.orientation[1] = quat.x();
  ref.orientation[2] = quat.y();
  ref.orientation[3] = quat.z();
  ref.duration_s = duration_s;
  return ref;
}

TEST_CASE("the status gives each joint's limits, the bounds in force and its rows", "[daemon]") {
  test::SimLoop loop(kSquat);
  loop.Steps(500);
  const S& st = loop.status;
  REQUIRE(st.num_joints == loop.controller->robot().num_joints());
  const int knee = Joint(loop, "LKneeSag"), elbow = Joint(loop, "LElbj");
  // Legs 20 N m, sigma 0.85 (form tighten): 17 N m in force.
  CHECK(st.tau_limit_max[knee] == 20.0);
  CHECK(st.tau_limit_min[knee] == -20.0);
  CHECK(st.tau_max[knee] == Approx(17.0));
  CHECK(st.tau_min[knee] == Approx(-17.0));
  CHECK(st.tau_limit_max[elbow] == 50.0);
  CHECK(st.tau_max[elbow] == Approx(42.5));
  for (int j = 0; j < st.num_joints; ++j) {
    INFO(st.joint_name[j]);
    CHECK(st.tau_min[j] >= st.tau_limit_min[j]);
    CHECK(st.tau_max[j] <= st.tau_limit_max[j]);
    CHECK(st.torque_row[j] != S::TORQUE_ROW_OFF);
    CHECK(st.torque_row[j] != S::TORQUE_ROW_RELAXED);
    CHECK(st.torque_fault[j] == 0);
    // Standing: the prediction is the torque the next state reports.
    CHECK(st.tau_predicted[j] == Approx(0.0).margin(25.0));
  }
  CHECK(st.trajectory_rate == 1.0);
  CHECK(st.constraint_name == loop.controller->stack().constraint_names);
  for (int k = 0; k < st.num_constraints; ++k) CHECK(st.constraint_enabled[k]);
  CHECK(st.fault.empty());
  // The prediction of this tick against the torque the next state reports.
  const double predicted = st.tau_predicted[knee];
  loop.Measure();
  CHECK(loop.state.tau[knee] == Approx(predicted).margin(0.05));
}

TEST_CASE("a task's error is that of the rows it controls", "[daemon]") {
  test::SimLoop loop(kSquat);
  loop.Steps(100);
  REQUIRE(loop.controller->ApplyReference(MoveLeftWrist(loop, {0.0, 0.0, -0.05}, 0.2), loop.now_s()).empty());
  loop.Steps(100);
  const S& st = loop.status;
  const auto& names = st.task_name;
  const int wrist = static_cast<int>(std::find(names.begin(), names.end(), "left_wrist") - names.begin());
  REQUIRE(wrist < st.num_tasks);
  const auto* task = loop.controller->stack().task<controllers::CartesianTask>("left_wrist");
  // left_wrist controls rows 0-2 (position): its orientation error is not in it.
  CHECK(st.task_error[wrist] == Approx(task->error().head<3>().norm()));
  CHECK(st.task_error[wrist] > 0.0);
}

TEST_CASE("a joint that cannot hold its posture within its limit is relaxed to hold it, "
          "and the status says so", "[daemon]") {
  test::SimLoop loop(kSquat);
  loop.Steps(500);
  const int knee = Joint(loop, "LKneeSag");
  const double hold = std::abs(loop.status.tau_predicted[knee]);
  REQUIRE(hold > 4.0);
  const double base_z = loop.sent.base_position[2];
  // A knee limit at a third of what holding the crouch takes.
  REQUIRE(loop.controller->ApplyReference(TorqueLimit("LKneeSag", hold / 3.0), loop.now_s()).empty());
  loop.Steps(1000);
  const S& st = loop.status;
  CHECK(st.torque_row[knee] == S::TORQUE_ROW_RELAXED);
  CHECK(st.tau_limit_max[knee] == Approx(hold / 3.0));
  CHECK(st.fault.find("LKneeSag") != std::string::npos);
  CHECK((st.torque_fault[knee] & S::TORQUE_FAULT_MEASURED) != 0);
  CHECK(st.mode == wbc::joint_command_t::MODE_TRACK);
  // It holds: the waist did not sink.
  CHECK(std::abs(loop.sent.base_position[2] - base_z) < 0.005);
}

TEST_CASE("while torque rows bind the trajectories slow down, and resume after", "[daemon]") {
  test::SimLoop loop(kSquat);
  loop.Steps(500);
  // The left shoulder and elbow limited to 3 N m, the hand raised 10 cm
  // forward in 0.3 s: faster than 3 N m can lift the arm.
  for (const char* joint : {"LShSag", "LShLat", "LElbj"}) {
    REQUIRE(loop.controller->ApplyReference(TorqueLimit(joint, 3.0), loop.now_s()).empty());
  }
  REQUIRE(loop.controller->ApplyReference(MoveLeftWrist(loop, {0.1, 0.0, 0.1}, 0.3), loop.now_s()).empty());
  double slowest = 1.0;
  for (int k = 0; k < 600; ++k) {
    loop.Step();
    slowest = std::min(slowest, loop.status.trajectory_rate);
  }
  CHECK(slowest < 0.5);
  // Back down and the limits back up: nothing binds, full speed again.
  for (const char* joint : {"LShSag", "LShLat", "LElbj"}) {
    REQUIRE(loop.controller->ApplyReference(TorqueLimit(joint, 50.0), loop.now_s()).empty());
  }
  REQUIRE(loop.controller->ApplyReference(MoveLeftWrist(loop, {-0.1, 0.0, -0.1}, 1.0), loop.now_s()).empty());
  loop.Steps(2000);
  CHECK(loop.status.trajectory_rate == 1.0);
}

}  // namespace
}  // namespace wbc::daemon
