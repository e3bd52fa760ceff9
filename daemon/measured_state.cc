#include "daemon/measured_state.h"

#include <cmath>

namespace wbc::daemon {
namespace {

bool AllFinite(const std::vector<double>& values) {
  for (double x : values) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

template <int N>
bool AllFinite(const double (&values)[N]) {
  for (double x : values) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

}  // namespace

void MeasuredState::Resize(const model::RobotModel& robot) {
  q = Eigen::VectorXd::Zero(robot.nq());
  v = Eigen::VectorXd::Zero(robot.nv());
  tau = Eigen::VectorXd::Zero(robot.num_joints());
  wrenches.reserve(8);
}

std::string DecodeState(const wbc::robot_state_t& msg, const model::RobotModel& robot,
                        MeasuredState& out) {
  const int n = robot.num_joints();
  if (msg.num_joints != n || static_cast<int>(msg.joint_name.size()) != n ||
      static_cast<int>(msg.q.size()) != n || static_cast<int>(msg.qd.size()) != n ||
      static_cast<int>(msg.tau.size()) != n) {
    return "state has " + std::to_string(msg.num_joints) + " joints, the robot has " +
           std::to_string(n);
  }
  for (int j = 0; j < n; ++j) {
    if (msg.joint_name[j] != robot.joint_names()[j]) {
      return "state joint " + std::to_string(j) + " is '" + msg.joint_name[j] +
             "', expected '" + robot.joint_names()[j] + "' (joint order must match the URDF)";
    }
  }
  if (!AllFinite(msg.q) || !AllFinite(msg.qd) || !AllFinite(msg.tau) ||
      !AllFinite(msg.base_position) || !AllFinite(msg.base_orientation) ||
      !AllFinite(msg.base_linear_velocity) || !AllFinite(msg.base_angular_velocity)) {
    return "state has a non-finite value";
  }
  const Eigen::Map<const Eigen::Vector4d> quat(msg.base_orientation);
  if (quat.norm() < 0.5) return "state base orientation is not a unit quaternion";
  if (msg.num_wrenches != static_cast<int>(msg.wrenches.size()) || msg.num_wrenches > 8) {
    return "state has " + std::to_string(msg.num_wrenches) + " wrenches (at most 8)";
  }
  for (const wbc::wrench_t& w : msg.wrenches) {
    if (!AllFinite(w.force) || !AllFinite(w.torque)) {
      return "wrench at '" + w.frame + "' has a non-finite value";
    }
  }

  out.utime = msg.utime;
  out.seq = msg.seq;
  out.q.head<3>() = Eigen::Map<const Eigen::Vector3d>(msg.base_position);
  out.q.segment<4>(3) = quat.normalized();
  out.v.head<3>() = Eigen::Map<const Eigen::Vector3d>(msg.base_linear_velocity);
  out.v.segment<3>(3) = Eigen::Map<const Eigen::Vector3d>(msg.base_angular_velocity);
  for (int j = 0; j < n; ++j) {
    out.q[robot.qpos_address(j)] = msg.q[j];
    out.v[robot.dof_address(j)] = msg.qd[j];
    out.tau[j] = msg.tau[j];
  }
  out.wrenches.resize(msg.wrenches.size());
  for (size_t k = 0; k < msg.wrenches.size(); ++k) {
    out.wrenches[k].frame = msg.wrenches[k].frame;
    out.wrenches[k].force_S = Eigen::Map<const Eigen::Vector3d>(msg.wrenches[k].force);
    out.wrenches[k].torque_S = Eigen::Map<const Eigen::Vector3d>(msg.wrenches[k].torque);
  }
  return "";
}

}  // namespace wbc::daemon
