// Measured kinematics from a robot_state_t on the COMAN model.

#include <catch2/catch.hpp>

#include "scenario/state_kinematics.h"
#include "tests/support/coman.h"

namespace wbc::scenario {
namespace {

// A state message of configuration q (nq) with zero velocities.
wbc::robot_state_t StateOf(const model::RobotModel& robot, const Eigen::VectorXd& q) {
  wbc::robot_state_t s{};
  s.num_joints = robot.num_joints();
  s.joint_name = robot.joint_names();
  for (int j = 0; j < robot.num_joints(); ++j) {
    s.q.push_back(q[robot.qpos_address(j)]);
    s.qd.push_back(0.0);
    s.tau.push_back(0.0);
  }
  for (int i = 0; i < 3; ++i) {
    s.base_position[i] = q[i];
    s.base_linear_velocity[i] = 0.0;
    s.base_angular_velocity[i] = 0.0;
  }
  for (int i = 0; i < 4; ++i) s.base_orientation[i] = q[3 + i];
  s.num_wrenches = 0;
  return s;
}

}  // namespace

TEST_CASE("home keyframe: soles on the floor, wrists mirrored, q rebuilt exactly") {
  auto robot = test::LoadComan();
  const Eigen::VectorXd home = robot->Keyframe("home");
  StateKinematics kin(robot.get(), {{"left_wrist", "l_wrist", "world"}, {"right_wrist", "r_wrist", "world"}},
                      {"l_sole", "r_sole"});
  const wbc::robot_state_t s = StateOf(*robot, home);
  kin.CheckJointNames(s);
  kin.Update(s);
  CHECK((kin.q() - home).norm() < 1e-12);
  CHECK(kin.FootPosition(0).z() == Approx(0.0).margin(0.01));
  CHECK(kin.FootPosition(1).z() == Approx(0.0).margin(0.01));
  CHECK(kin.TaskPose(0).translation().y() == Approx(-kin.TaskPose(1).translation().y()).margin(1e-6));
  CHECK(kin.TaskPose(0).translation().z() > 0.3);
  // Moving the base up by 0.1 m lifts every frame by 0.1 m.
  wbc::robot_state_t up = s;
  up.base_position[2] += 0.1;
  const double z0 = kin.TaskPose(0).translation().z();
  kin.Update(up);
  CHECK(kin.TaskPose(0).translation().z() == Approx(z0 + 0.1));
  CHECK(kin.FootPosition(1).z() == Approx(0.1).margin(0.01));
}

TEST_CASE("a task with a base frame is measured relative to it") {
  auto robot = test::LoadComan();
  const Eigen::VectorXd home = robot->Keyframe("home");
  StateKinematics kin(robot.get(), {{"w", "l_wrist", "Waist"}}, {});
  kin.Update(StateOf(*robot, home));
  const Eigen::Isometry3d X_WB = robot->FramePose(robot->FrameIndex("Waist"));
  const Eigen::Isometry3d X_WD = robot->FramePose(robot->FrameIndex("l_wrist"));
  CHECK((kin.TaskPose(0).translation() - (X_WB.inverse() * X_WD).translation()).norm() < 1e-12);
}

TEST_CASE("joint names are checked, never reordered") {
  auto robot = test::LoadComan();
  StateKinematics kin(robot.get(), {}, {"l_sole"});
  wbc::robot_state_t s = StateOf(*robot, robot->Keyframe("home"));
  std::swap(s.joint_name[0], s.joint_name[1]);
  CHECK_THROWS_WITH(kin.CheckJointNames(s), Catch::Contains("URDF order"));
  s = StateOf(*robot, robot->Keyframe("home"));
  s.num_joints -= 1;
  CHECK_THROWS_WITH(kin.CheckJointNames(s), Catch::Contains("joints"));
  CHECK_THROWS_AS(StateKinematics(robot.get(), {{"t", "l_hand_typo", "world"}}, {}),
                  std::invalid_argument);
}

}  // namespace wbc::scenario
