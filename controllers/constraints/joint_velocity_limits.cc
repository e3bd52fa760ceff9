#include "controllers/constraints/joint_velocity_limits.h"

#include <limits>
#include <stdexcept>

namespace wbc::controllers {

JointVelocityLimits::JointVelocityLimits(std::string name, Config config,
                                         const model::RobotModel& robot)
    : Constraint(std::move(name)) {
  if (!(config.limit >= 0.0)) {
    throw std::invalid_argument("joint velocity limits '" + name_ +
                                "': limit must be >= 0 rad/s (0: URDF limits)");
  }
  const int n = robot.num_joints();
  vmax_.resize(n);
  dof_.resize(n);
  for (int j = 0; j < n; ++j) {
    const auto& joint = robot.description().joints[j];
    vmax_[j] = config.limit > 0.0 ? config.limit : joint.limits.velocity;
    if (!(vmax_[j] > 0.0)) {
      throw std::invalid_argument("joint velocity limits '" + name_ + "': joint '" + joint.name +
                                  "' has no URDF velocity limit; give `limit` explicitly");
    }
    dof_[j] = robot.dof_address(j);
  }
  ResetRowsAndBounds(robot.nv());
}

void JointVelocityLimits::SetJointLimit(const model::RobotModel& robot, const std::string& joint,
                                        double vmax) {
  const int j = robot.description().JointIndex(joint);
  if (!(vmax > 0.0)) {
    throw std::invalid_argument("joint velocity limit of '" + joint + "' must be > 0 rad/s");
  }
  vmax_[j] = vmax;
}

void JointVelocityLimits::Update(const model::RobotModel& robot, const ControlContext& context) {
  const bool acceleration = context.level == ControlLevel::kAcceleration;
  relaxation_limit_ = 0.5 * vmax_.minCoeff() / (acceleration ? context.dt_s : 1.0);
  for (int j = 0; j < static_cast<int>(dof_.size()); ++j) {
    const int i = dof_[j];
    if (acceleration) {
      const double qd = robot.v()[i];
      lb_[i] = (-vmax_[j] - qd) / context.dt_s;
      ub_[i] = (vmax_[j] - qd) / context.dt_s;
    } else {
      lb_[i] = -vmax_[j];
      ub_[i] = vmax_[j];
    }
  }
}

}  // namespace wbc::controllers
