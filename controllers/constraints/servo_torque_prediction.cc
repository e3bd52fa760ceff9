#include "controllers/constraints/servo_torque_prediction.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace wbc::controllers {

ServoTorquePrediction::ServoTorquePrediction(const model::RobotModel& robot,
                                             model::ServoModel servo,
                                             std::vector<int> contact_frames)
    : servo_(std::move(servo)), dynamics_(robot, std::move(contact_frames)) {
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
  servo_out_ = Eigen::VectorXd::Zero(n);
  qd_ = Eigen::VectorXd::Zero(n);
  qdd_meas_ = Eigen::VectorXd::Zero(n);
  qd_previous_ = Eigen::VectorXd::Zero(n);
  df_ = Eigen::VectorXd::Zero(robot.nv());
  dqdd_ = Eigen::VectorXd::Zero(robot.nv());
}

void ServoTorquePrediction::Update(const model::RobotModel& robot, const ControlContext& context,
                                   const Eigen::Ref<const Eigen::VectorXd>& q_meas,
                                   const Eigen::Ref<const Eigen::VectorXd>& v_meas,
                                   const Eigen::Ref<const Eigen::VectorXd>& tau_meas) {
  const double T = context.dt_s;
  const double h = T / servo_.substeps;
  const bool velocity = context.level == ControlLevel::kVelocity;
  const Eigen::VectorXd& kp = servo_.kp;
  const Eigen::VectorXd& kd = servo_.kd;
  const int n = static_cast<int>(dof_.size());
  for (int j = 0; j < n; ++j) {
    const double q_m = robot.q()[qpos_[j]];
    const double v_m = robot.v()[dof_[j]];
    const double q = q_meas[qpos_[j]];
    const double qd = v_meas[dof_[j]];
    slope_[j] = velocity ? kp[j] * T + kd[j] : kp[j] * T * T + kd[j] * T;
    // Both levels' reference at x_lin (v_m, resp. 0): q_m + dT v_m, v_m.
    servo_out_[j] = kp[j] * (q_m + T * v_m - q) + kd[j] * (v_m - qd);
    qd_[j] = qd;
    qdd_meas_[j] = has_previous_ ? (qd - qd_previous_[j]) / T : 0.0;
    qd_previous_[j] = qd;
  }
  has_previous_ = true;
  if (servo_.substeps > 1 && dynamics_.Prepare(robot)) {
    for (int i = 1; i < servo_.substeps; ++i) {
      df_.setZero();
      for (int j = 0; j < n; ++j) {
        df_[dof_[j]] = std::clamp(servo_out_[j], -effort_[j], effort_[j]) - tau_meas[j];
      }
      dynamics_.Response(robot, df_, dqdd_);
      for (int j = 0; j < n; ++j) {
        const double qdd = qdd_meas_[j] + dqdd_[dof_[j]];
        qd_[j] += h * qdd;
        servo_out_[j] -= kp[j] * h * qd_[j] + kd[j] * h * qdd;
      }
    }
  }
  for (int j = 0; j < n; ++j) {
    const double x_lin = velocity ? robot.v()[dof_[j]] : 0.0;
    offset_[j] = servo_out_[j] - slope_[j] * x_lin;
  }
}

void ServoTorquePrediction::Predict(const Eigen::Ref<const Eigen::VectorXd>& x,
                                    Eigen::Ref<Eigen::VectorXd> tau) const {
  for (int j = 0; j < static_cast<int>(dof_.size()); ++j) {
    tau[j] = std::clamp(slope_[j] * x[dof_[j]] + offset_[j], -effort_[j], effort_[j]);
  }
}

}  // namespace wbc::controllers
