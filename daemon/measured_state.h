#pragma once
// The robot's measured state as the controller uses it, and the one pure
// function that turns a WBC_STATE message into it.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/robot_model.h"
#include "wbc/robot_state_t.hpp"

namespace wbc::daemon {

// A force/torque reading in its sensor frame: the wrench the distal side
// (environment) applies to the robot at the sensor origin, sensor axes.
struct MeasuredWrench {
  std::string frame;
  Eigen::Vector3d force_S = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d torque_S = Eigen::Vector3d::Zero();  // Nm
};

struct MeasuredState {
  int64_t utime = 0;  // us
  int64_t seq = -1;
  Eigen::VectorXd q;    // (nq) MuJoCo order, base quaternion normalised
  Eigen::VectorXd v;    // (nv) MuJoCo order
  Eigen::VectorXd tau;  // (num_joints) URDF order, Nm
  std::vector<MeasuredWrench> wrenches;

  // Sizes every member for `robot` (call once; decoding then allocates nothing).
  void Resize(const model::RobotModel& robot);
};

// Converts `msg` into `out` for `robot`. Returns an empty string on success,
// otherwise one line saying what is wrong (wrong joint count or order, a
// non-finite value, a zero quaternion, too many wrenches); `out` is then left
// unchanged. The joint order must equal the robot's URDF order exactly: a
// mismatch is reported, never silently reordered.
std::string DecodeState(const wbc::robot_state_t& msg, const model::RobotModel& robot,
                        MeasuredState& out);

}  // namespace wbc::daemon
