#include "controllers/constraints/servo_torque_prediction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wbc::controllers {

ServoTorquePrediction::ServoTorquePrediction(const model::RobotModel& robot,
                                             model::ServoModel servo)
    : servo_(std::move(servo)) {
  const int n = robot.num_joints();
  if (servo_.kp.size() != n || servo_.kd.size() != n) {
    throw std::invalid_argument("servo model: kp and kd need " + std::to_string(n) +
                                " entries (one per joint)");
  }
  if ((servo_.kp.array() < 0.0).any() || (servo_.kd.array() < 0.0).any()) {
    throw std::invalid_argument("servo model: gains must be >= 0");
  }
  if (servo_.substeps < 1) {
    throw std::invalid_argument("servo model: substeps must be >= 1, got " +
                                std::to_string(servo_.substeps));
  }
  effort_.resize(n);
  for (int j = 0; j < n; ++j) {
    dof_.push_back(robot.dof_address(j));
    qpos_.push_back(robot.qpos_address(j));
    effort_[j] = robot.description().joints[j].limits.effort;
  }
  slope_ = Eigen::VectorXd::Zero(n);
  offset_ = Eigen::VectorXd::Zero(n);
  q_previous_ = Eigen::VectorXd::Zero(n);
  qd_previous_ = Eigen::VectorXd::Zero(n);
  q_ref_sent_ = Eigen::VectorXd::Zero(n);
  qd_ref_sent_ = Eigen::VectorXd::Zero(n);
}

void ServoTorquePrediction::SetSentReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                                             const Eigen::Ref<const Eigen::VectorXd>& qd_ref) {
  q_ref_sent_ = q_ref;
  qd_ref_sent_ = qd_ref;
  has_sent_ = true;
}

void ServoTorquePrediction::Update(const model::RobotModel& robot, const ControlContext& context,
                                   const Measured& measured) {
  const double T = context.dt_s;
  // A last state one period ago, or none (a new stream, or a gap).
  if (has_previous_ && std::abs(measured.t_s - t_previous_s_ - T) > 0.5 * T) Reset();
  const auto& q_meas = measured.q;
  const auto& v_meas = measured.v;
  const auto& tau_meas = measured.tau;
  const int n_sub = servo_.substeps - 1;  // the substeps before the last
  const double h = T / servo_.substeps;
  const bool velocity = context.level == ControlLevel::kVelocity;
  const bool infer = has_previous_ && has_sent_ && n_sub > 0 && tau_meas.size() == effort_.size();
  const Eigen::VectorXd& kp = servo_.kp;
  const Eigen::VectorXd& kd = servo_.kd;
  for (int j = 0; j < static_cast<int>(dof_.size()); ++j) {
    const double q_m = robot.q()[qpos_[j]];
    const double v_m = robot.v()[dof_[j]];
    const double q = q_meas[qpos_[j]];
    double qd = v_meas[dof_[j]];
    double a = has_previous_ ? (qd - qd_previous_[j]) / T : 0.0;
    const double den = kp[j] * h * h * n_sub * (n_sub + 1) / 2.0 + kd[j] * n_sub * h;
    if (infer && den > 0.0 && std::abs(tau_meas[j]) < effort_[j]) {
      const double q0 = q_previous_[j], qd0 = qd_previous_[j];
      a = (kp[j] * (q_ref_sent_[j] - q0 - n_sub * h * qd0) + kd[j] * (qd_ref_sent_[j] - qd0) -
           tau_meas[j]) / den;
    }
    q_previous_[j] = q;
    qd_previous_[j] = qd;
    slope_[j] = velocity ? kp[j] * T + kd[j] : kp[j] * T * T + kd[j] * T;
    // Both levels' reference at x_lin (v_m, resp. 0): q_m + dT v_m, v_m.
    double servo_out = kp[j] * (q_m + T * v_m - q) + kd[j] * (v_m - qd);
    for (int i = 0; i < n_sub; ++i) {
      qd += h * a;
      servo_out -= kp[j] * h * qd + kd[j] * h * a;
    }
    const double x_lin = velocity ? v_m : 0.0;
    offset_[j] = servo_out - slope_[j] * x_lin;
  }
  t_previous_s_ = measured.t_s;
  has_previous_ = true;
}

void ServoTorquePrediction::Predict(const Eigen::Ref<const Eigen::VectorXd>& x,
                                    Eigen::Ref<Eigen::VectorXd> tau) const {
  for (int j = 0; j < static_cast<int>(dof_.size()); ++j) {
    tau[j] = std::clamp(slope_[j] * x[dof_[j]] + offset_[j], -effort_[j], effort_[j]);
  }
}

}  // namespace wbc::controllers
