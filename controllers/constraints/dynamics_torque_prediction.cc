#include "controllers/constraints/dynamics_torque_prediction.h"

#include <stdexcept>
#include <string>

namespace wbc::controllers {

DynamicsTorquePrediction::DynamicsTorquePrediction(const model::RobotModel& robot,
                                                   double horizon_s, double velocity_alpha)
    : horizon_s_(horizon_s), velocity_alpha_(velocity_alpha) {
  if (!(horizon_s_ >= 0.0)) {
    throw std::invalid_argument("horizon must be > 0 s (or absent), got " + std::to_string(horizon_s));
  }
  if (!(velocity_alpha_ > 0.0 && velocity_alpha_ <= 1.0)) {
    throw std::invalid_argument("velocity_alpha must be in (0, 1], got " +
                                std::to_string(velocity_alpha));
  }
  const int n = robot.num_joints();
  for (int j = 0; j < n; ++j) dof_.push_back(robot.dof_address(j));
  slope_ = Eigen::MatrixXd::Zero(n, robot.nv());
  offset_ = Eigen::VectorXd::Zero(n);
  D_a_ = Eigen::VectorXd::Zero(n);
  Mqd_a_ = Eigen::VectorXd::Zero(n);
  qd_f_ = Eigen::VectorXd::Zero(robot.nv());
}

void DynamicsTorquePrediction::Update(const model::RobotModel& robot, const ControlContext& context,
                                      const Eigen::Ref<const Eigen::VectorXd>& contact_force) {
  dt_s_ = horizon_s_ > 0.0 ? horizon_s_ : context.dt_s;
  if (!has_velocity_) {
    qd_f_ = robot.v();
    has_velocity_ = true;
  } else {
    qd_f_ += velocity_alpha_ * (robot.v() - qd_f_);
  }
  const Eigen::MatrixXd& M = robot.mass_matrix();
  const bool velocity = context.level == ControlLevel::kVelocity;
  for (int j = 0; j < static_cast<int>(dof_.size()); ++j) {
    const int i = dof_[j];
    D_a_[j] = contact_force[i] - robot.bias()[i];
    Mqd_a_[j] = M.row(i).dot(qd_f_);
    if (velocity) {
      slope_.row(j) = M.row(i) / dt_s_;
      offset_[j] = -Mqd_a_[j] / dt_s_ - D_a_[j];
    } else {
      slope_.row(j) = M.row(i);
      offset_[j] = -D_a_[j];
    }
  }
}

void DynamicsTorquePrediction::Predict(const Eigen::Ref<const Eigen::VectorXd>& x,
                                       Eigen::Ref<Eigen::VectorXd> tau) const {
  tau.noalias() = slope_ * x;
  tau += offset_;
}

}  // namespace wbc::controllers
