#pragma once
// The generalised force of wrenches that the environment applies to the
// robot. THE one place where the project's contact sign lives:
//
//   M qdd + h = S^T tau + sum_c J_c^T w_c       (docs/architecture.md, Conventions)
//
// w_c = [force; torque] (6), world-aligned, taken about the origin of frame
// c, applied BY the environment (floor, distal side of a sensor) TO the
// robot; J_c = RobotModel::FrameJacobian(c) (6 x nv). The paper writes
// tau - J_c^T f_c, i.e. f_c = -w_c (the force the robot applies).
// Everything else (TorqueLimits' D = -h + sum J^T w, its predicted torques
// tau = M qdd + h - sum J^T w) uses this function's output and never
// restates the sign.

#include <vector>

#include <Eigen/Core>

#include "model/robot_model.h"

namespace wbc::controllers {

// tau_c = sum_c J_c^T w_c. frames (k) are RobotModel frame indices, w_W (k)
// their wrenches; tau_c (nv x 1); J_scratch (6 x nv) is overwritten.
// No allocation. Precondition: frames.size() == w_W.size().
void ContactGeneralizedForce(const model::RobotModel& robot, const std::vector<int>& frames,
                             const std::vector<model::Vector6d>& w_W,
                             Eigen::Ref<Eigen::VectorXd> tau_c,
                             Eigen::Ref<Eigen::MatrixXd> J_scratch);

}  // namespace wbc::controllers
