#include "controllers/constraints/cartesian_velocity_limits.h"

#include <limits>
#include <stdexcept>

namespace wbc::controllers {

CartesianVelocityLimits::CartesianVelocityLimits(std::string name, Config config,
                                                 const model::RobotModel& robot)
    : Constraint(std::move(name)), cfg_(std::move(config)),
      frame_(robot.FrameIndex(cfg_.distal_link)) {
  if (!(cfg_.linear_limit > 0.0) || !(cfg_.angular_limit > 0.0)) {
    throw std::invalid_argument("Cartesian velocity limits '" + name_ +
                                "': linear_limit and angular_limit must be > 0");
  }
  if (cfg_.indices.empty()) {
    rows_ = {0, 1, 2, 3, 4, 5};
  } else {
    for (size_t k = 0; k < cfg_.indices.size(); ++k) {
      const int i = cfg_.indices[k];
      if (i < 0 || i > 5 || (k > 0 && i <= cfg_.indices[k - 1])) {
        throw std::invalid_argument("Cartesian velocity limits '" + name_ +
                                    "': indices must be strictly increasing in [0, 6)");
      }
    }
    rows_ = cfg_.indices;
  }
  const int m = static_cast<int>(rows_.size());
  J_ = Eigen::MatrixXd::Zero(6, robot.nv());
  C_ = Eigen::MatrixXd::Zero(m, robot.nv());
  l_.resize(m);
  u_.resize(m);
  const double inf = std::numeric_limits<double>::infinity();
  lb_ = Eigen::VectorXd::Constant(robot.nv(), -inf);
  ub_ = Eigen::VectorXd::Constant(robot.nv(), inf);
}

void CartesianVelocityLimits::Update(const model::RobotModel& robot,
                                     const ControlContext& context) {
  robot.FrameJacobian(frame_, J_);
  const bool acceleration = context.level == ControlLevel::kAcceleration;
  model::Vector6d Jv = model::Vector6d::Zero(), Jdv = model::Vector6d::Zero();
  if (acceleration) {
    Jv.noalias() = J_ * robot.v();
    Jdv = robot.FrameBiasAcceleration(frame_);
  }
  for (int k = 0; k < static_cast<int>(rows_.size()); ++k) {
    const int i = rows_[k];
    const double vmax = i < 3 ? cfg_.linear_limit : cfg_.angular_limit;
    C_.row(k) = J_.row(i);
    if (acceleration) {
      l_[k] = (-vmax - Jv[i]) / context.dt_s - Jdv[i];
      u_[k] = (vmax - Jv[i]) / context.dt_s - Jdv[i];
    } else {
      l_[k] = -vmax;
      u_[k] = vmax;
    }
  }
}

}  // namespace wbc::controllers
