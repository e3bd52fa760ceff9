#include "controllers/constraints/torque_limits.h"

#include <limits>
#include <stdexcept>

#include "controllers/constraints/contact_generalized_force.h"

namespace wbc::controllers {
namespace {

std::string JoinKeys(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

TorqueLimits::TorqueLimits(std::string name, Config config, const model::RobotModel& robot)
    : Constraint(std::move(name)), cfg_(std::move(config)) {
  if (!(cfg_.sigma > 0.0 && cfg_.sigma <= 1.0)) {
    throw std::invalid_argument("torque limits '" + name_ + "': sigma must be in (0, 1], got " +
                                std::to_string(cfg_.sigma));
  }
  if (!(cfg_.velocity_alpha > 0.0 && cfg_.velocity_alpha <= 1.0)) {
    throw std::invalid_argument("torque limits '" + name_ + "': velocity_alpha must be in (0, 1], got " +
                                std::to_string(cfg_.velocity_alpha));
  }
  if (!(cfg_.alpha > 0.0 && cfg_.alpha <= 1.0)) {
    throw std::invalid_argument("torque limits '" + name_ + "': alpha must be in (0, 1], got " +
                                std::to_string(cfg_.alpha));
  }
  for (const auto& frame : cfg_.contacts) frames_.push_back(robot.FrameIndex(frame));
  const int n = robot.num_joints();
  const int nv = robot.nv();
  tau_min_.resize(n);
  tau_max_.resize(n);
  dof_.resize(n);
  for (int j = 0; j < n; ++j) {
    const double effort = robot.description().joints[j].limits.effort;
    tau_max_[j] = effort;
    tau_min_[j] = -effort;
    dof_[j] = robot.dof_address(j);
  }
  for (const auto& [key, tau] : cfg_.limits) SetLimit(robot, key, tau);
  for (int j = 0; j < n; ++j) {
    if (!(tau_max_[j] > 0.0)) {
      throw std::invalid_argument("torque limits '" + name_ + "': joint '" +
                                  robot.joint_names()[j] +
                                  "' has no URDF effort limit; set one under `limits`");
    }
  }
  w_S_.assign(frames_.size(), model::Vector6d::Zero());
  w_W_.assign(frames_.size(), model::Vector6d::Zero());
  has_measurement_.assign(frames_.size(), false);
  tau_c_ = Eigen::VectorXd::Zero(nv);
  D_ = Eigen::VectorXd::Zero(nv);
  qd_f_ = Eigen::VectorXd::Zero(nv);
  D_a_ = Eigen::VectorXd::Zero(n);
  Mqd_a_ = Eigen::VectorXd::Zero(n);
  J_ = Eigen::MatrixXd::Zero(6, nv);
  C_ = Eigen::MatrixXd::Zero(n, nv);
  l_ = Eigen::VectorXd::Zero(n);
  u_ = Eigen::VectorXd::Zero(n);
  const double inf = std::numeric_limits<double>::infinity();
  lb_ = Eigen::VectorXd::Constant(nv, -inf);
  ub_ = Eigen::VectorXd::Constant(nv, inf);
}

int TorqueLimits::ContactIndex(const std::string& frame) const {
  for (size_t c = 0; c < cfg_.contacts.size(); ++c) {
    if (cfg_.contacts[c] == frame) return static_cast<int>(c);
  }
  return -1;
}

void TorqueLimits::SetMeasuredWrench(int contact, const Eigen::Vector3d& force_S,
                                     const Eigen::Vector3d& torque_S) {
  model::Vector6d w;
  w << force_S, torque_S;
  if (!has_measurement_[contact]) {
    w_S_[contact] = w;
    has_measurement_[contact] = true;
  } else {
    w_S_[contact] += cfg_.alpha * (w - w_S_[contact]);
  }
}

void TorqueLimits::SetMeasuredWrench(const std::string& frame, const Eigen::Vector3d& force_S,
                                     const Eigen::Vector3d& torque_S) {
  const int c = ContactIndex(frame);
  if (c < 0) {
    throw std::invalid_argument("torque limits '" + name_ + "': '" + frame +
                                "' is not one of its contacts: " + JoinKeys(cfg_.contacts));
  }
  SetMeasuredWrench(c, force_S, torque_S);
}

void TorqueLimits::ResetFilter() {
  for (size_t c = 0; c < w_S_.size(); ++c) {
    w_S_[c].setZero();
    has_measurement_[c] = false;
  }
  has_velocity_ = false;
}

void TorqueLimits::SetLimit(const model::RobotModel& robot, const std::string& joint_or_group,
                            double tau) {
  if (!(tau > 0.0)) {
    throw std::invalid_argument("torque limit of '" + joint_or_group +
                                "' must be > 0 N m, got " + std::to_string(tau));
  }
  const auto& description = robot.description();
  for (int j = 0; j < robot.num_joints(); ++j) {
    if (robot.joint_names()[j] == joint_or_group) {
      tau_min_[j] = -tau;
      tau_max_[j] = tau;
      return;
    }
  }
  const auto group = description.groups.find(joint_or_group);
  if (group == description.groups.end()) {
    std::vector<std::string> groups;
    for (const auto& g : description.groups) groups.push_back(g.first);
    throw std::invalid_argument("'" + joint_or_group +
                                "' is neither a joint nor an SRDF group; joints are: " +
                                JoinKeys(robot.joint_names()) + "; groups are: " + JoinKeys(groups));
  }
  for (const auto& joint : group->second) {
    const int j = description.JointIndex(joint);
    tau_min_[j] = -tau;
    tau_max_[j] = tau;
  }
}

void TorqueLimits::Update(const model::RobotModel& robot, const ControlContext& context) {
  dt_s_ = cfg_.horizon_s > 0.0 ? cfg_.horizon_s : context.dt_s;
  level_ = context.level;
  for (size_t c = 0; c < frames_.size(); ++c) {
    const Eigen::Matrix3d R_WS = robot.FramePose(frames_[c]).linear();
    w_W_[c].head<3>() = R_WS * w_S_[c].head<3>();
    w_W_[c].tail<3>() = R_WS * w_S_[c].tail<3>();
  }
  ContactGeneralizedForce(robot, frames_, w_W_, tau_c_, J_);
  D_ = tau_c_ - robot.bias();  // D = -h + sum J^T w
  const Eigen::MatrixXd& M = robot.mass_matrix();
  if (!has_velocity_) {
    qd_f_ = robot.v();
    has_velocity_ = true;
  } else {
    qd_f_ += cfg_.velocity_alpha * (robot.v() - qd_f_);
  }
  const Eigen::VectorXd& qd = qd_f_;
  for (int j = 0; j < static_cast<int>(dof_.size()); ++j) {
    const int i = dof_[j];
    C_.row(j) = M.row(i);
    D_a_[j] = D_[i];
    Mqd_a_[j] = M.row(i).dot(qd);
  }
  if (level_ == ControlLevel::kAcceleration) {
    l_ = D_a_ + tau_min_;
    u_ = D_a_ + tau_max_;
  } else {
    const double s = cfg_.sigma;
    l_ = s * (dt_s_ * (D_a_ + tau_min_) + Mqd_a_);
    u_ = s * (dt_s_ * (D_a_ + tau_max_) + Mqd_a_);
  }
}

void TorqueLimits::PredictedTorques(const Eigen::Ref<const Eigen::VectorXd>& x,
                                    Eigen::Ref<Eigen::VectorXd> tau) const {
  tau.noalias() = C_ * x;
  if (level_ == ControlLevel::kAcceleration) {
    tau -= D_a_;
  } else {
    tau = (tau - Mqd_a_) / dt_s_ - D_a_;
  }
}

}  // namespace wbc::controllers
