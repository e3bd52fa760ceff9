#include "controllers/constraints/joint_position_limits.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace wbc::controllers {

JointPositionLimits::JointPositionLimits(std::string name, Config config,
                                         const model::RobotModel& robot)
    : Constraint(std::move(name)), cfg_(config) {
  if (!(cfg_.gain > 0.0 && cfg_.gain <= 1.0)) {
    throw std::invalid_argument("joint limits '" + name_ + "': gain must be in (0, 1]");
  }
  if (!(cfg_.recovery_velocity > 0.0)) {
    throw std::invalid_argument("joint limits '" + name_ + "': recovery_velocity must be > 0");
  }
  const int n = robot.num_joints();
  q_min_.resize(n);
  q_max_.resize(n);
  qpos_.resize(n);
  dof_.resize(n);
  for (int j = 0; j < n; ++j) {
    q_min_[j] = robot.description().joints[j].limits.lower;
    q_max_[j] = robot.description().joints[j].limits.upper;
    qpos_[j] = robot.qpos_address(j);
    dof_[j] = robot.dof_address(j);
  }
  ResetRowsAndBounds(robot.nv());
}

void JointPositionLimits::Update(const model::RobotModel& robot, const ControlContext& context) {
  const double dt = context.dt_s;
  const double g = cfg_.gain;
  const double v_rec = cfg_.recovery_velocity;
  const bool acceleration = context.level == ControlLevel::kAcceleration;
  for (int j = 0; j < static_cast<int>(dof_.size()); ++j) {
    const double q = robot.q()[qpos_[j]];
    double lo, hi;
    if (acceleration) {
      const double qd = robot.v()[dof_[j]];
      lo = g * (q_min_[j] - q - qd * dt) / (dt * dt);
      hi = g * (q_max_[j] - q - qd * dt) / (dt * dt);
      if (q < q_min_[j]) lo = std::min(lo, (v_rec - qd) / dt);
      if (q > q_max_[j]) hi = std::max(hi, (-v_rec - qd) / dt);
    } else {
      lo = g * (q_min_[j] - q) / dt;
      hi = g * (q_max_[j] - q) / dt;
      if (q < q_min_[j]) lo = std::min(lo, v_rec);   // > 0: back in, at most v_rec
      if (q > q_max_[j]) hi = std::max(hi, -v_rec);  // < 0
    }
    // Only one side can have been moved past the other.
    if (lo > hi) {
      if (q < q_min_[j]) {
        hi = lo;
      } else {
        lo = hi;
      }
    }
    lb_[dof_[j]] = lo;
    ub_[dof_[j]] = hi;
  }
}

}  // namespace wbc::controllers
