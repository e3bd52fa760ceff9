// DecodeState: WBC_STATE -> MeasuredState, and every way it refuses a message.

#include "daemon/measured_state.h"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "tests/support/coman.h"

namespace wbc::daemon {
namespace {

wbc::robot_state_t ValidState(const model::RobotModel& robot) {
  wbc::robot_state_t msg;
  msg.utime = 1234567;
  msg.seq = 42;
  msg.num_joints = robot.num_joints();
  msg.joint_name = robot.joint_names();
  for (int j = 0; j < robot.num_joints(); ++j) {
    msg.q.push_back(0.01 * j);
    msg.qd.push_back(-0.02 * j);
    msg.tau.push_back(0.5 * j);
  }
  const double p[3] = {0.1, -0.2, 0.48}, quat[4] = {2.0, 0.0, 0.0, 0.0};
  const double v[3] = {0.3, 0.2, 0.1}, w[3] = {-0.1, 0.05, 0.2};
  std::copy(p, p + 3, msg.base_position);
  std::copy(quat, quat + 4, msg.base_orientation);
  std::copy(v, v + 3, msg.base_linear_velocity);
  std::copy(w, w + 3, msg.base_angular_velocity);
  wbc::wrench_t wrench;
  wrench.frame = "l_leg_ft";
  wrench.force[2] = 150.0;
  wrench.torque[0] = 1.5;
  msg.wrenches.push_back(wrench);
  msg.num_wrenches = 1;
  return msg;
}

TEST_CASE("a valid state maps onto MuJoCo's coordinates", "[daemon]") {
  auto robot = test::LoadComan(false);
  MeasuredState state;
  state.Resize(*robot);
  const wbc::robot_state_t msg = ValidState(*robot);
  REQUIRE(DecodeState(msg, *robot, state).empty());
  CHECK(state.utime == msg.utime);
  CHECK(state.seq == msg.seq);
  CHECK(state.q.head<3>() == Eigen::Vector3d(0.1, -0.2, 0.48));
  CHECK(state.q.segment<4>(3) == Eigen::Vector4d(1, 0, 0, 0));  // normalised
  CHECK(state.v.head<6>()(5) == Approx(0.2));
  for (int j = 0; j < robot->num_joints(); ++j) {
    CHECK(state.q[robot->qpos_address(j)] == msg.q[j]);
    CHECK(state.v[robot->dof_address(j)] == msg.qd[j]);
    CHECK(state.tau[j] == msg.tau[j]);
  }
  REQUIRE(state.wrenches.size() == 1);
  CHECK(state.wrenches[0].frame == "l_leg_ft");
  CHECK(state.wrenches[0].force_S.z() == 150.0);
}

TEST_CASE("bad states are refused with a reason and change nothing", "[daemon]") {
  auto robot = test::LoadComan(false);
  MeasuredState state;
  state.Resize(*robot);
  REQUIRE(DecodeState(ValidState(*robot), *robot, state).empty());
  const Eigen::VectorXd q_before = state.q;

  wbc::robot_state_t swapped = ValidState(*robot);
  std::swap(swapped.joint_name[3], swapped.joint_name[4]);
  CHECK_THAT(DecodeState(swapped, *robot, state), Catch::Contains("joint order"));

  wbc::robot_state_t short_msg = ValidState(*robot);
  short_msg.num_joints -= 1;
  short_msg.joint_name.pop_back();
  short_msg.q.pop_back();
  short_msg.qd.pop_back();
  short_msg.tau.pop_back();
  CHECK_THAT(DecodeState(short_msg, *robot, state), Catch::Contains("28 joints"));

  wbc::robot_state_t nan_msg = ValidState(*robot);
  nan_msg.qd[7] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(DecodeState(nan_msg, *robot, state), Catch::Contains("non-finite"));

  wbc::robot_state_t bad_wrench = ValidState(*robot);
  bad_wrench.wrenches[0].force[1] = std::numeric_limits<double>::infinity();
  CHECK_THAT(DecodeState(bad_wrench, *robot, state), Catch::Contains("l_leg_ft"));

  wbc::robot_state_t zero_quat = ValidState(*robot);
  std::fill(zero_quat.base_orientation, zero_quat.base_orientation + 4, 0.0);
  CHECK_THAT(DecodeState(zero_quat, *robot, state), Catch::Contains("quaternion"));

  CHECK(state.q == q_before);
}

}  // namespace
}  // namespace wbc::daemon
