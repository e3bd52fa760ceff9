#include "model/base_estimator.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace wbc::model {

BaseEstimator::BaseEstimator(RobotModel& robot, Config config)
    : robot_(robot), config_(std::move(config)) {
  if (config_.feet.empty()) throw std::invalid_argument("base estimator: no feet");
  if (!(config_.contact_force_N > 0.0))
    throw std::invalid_argument("base estimator: contact_force_N must be > 0");
  if (!(config_.velocity_time_constant_s >= 0.0))
    throw std::invalid_argument("base estimator: velocity_time_constant_s must be >= 0");
  for (const auto& foot : config_.feet) foot_frames_.push_back(robot_.FrameIndex(foot));
  contact_.assign(foot_frames_.size(), 0);
  anchor_W_.assign(foot_frames_.size(), Eigen::Vector3d::Zero());
  q_ = Eigen::VectorXd::Zero(robot_.nq());
}

void BaseEstimator::Reset(const Eigen::Vector3d& p_WB) {
  p_WB_ = p_WB;
  v_WB_.setZero();
  std::fill(contact_.begin(), contact_.end(), 0);
}

void BaseEstimator::ResetOnGround(const Eigen::Quaterniond& R_WB,
                                  const Eigen::Ref<const Eigen::VectorXd>& q_joints) {
  PoseAtOrigin(R_WB, q_joints);
  double lowest = std::numeric_limits<double>::infinity();
  for (int frame : foot_frames_) lowest = std::min(lowest, robot_.FramePose(frame).translation().z());
  Reset(Eigen::Vector3d(0.0, 0.0, -lowest));
}

int BaseEstimator::feet_in_contact() const {
  return static_cast<int>(std::count(contact_.begin(), contact_.end(), 1));
}

void BaseEstimator::PoseAtOrigin(const Eigen::Quaterniond& R_WB,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_joints) {
  R_WB_ = R_WB.normalized();
  q_.head<3>().setZero();
  q_.segment<4>(3) << R_WB_.w(), R_WB_.x(), R_WB_.y(), R_WB_.z();
  for (int j = 0; j < robot_.num_joints(); ++j) q_[robot_.qpos_address(j)] = q_joints[j];
  robot_.UpdateFramePoses(q_);
}

void BaseEstimator::Update(const Eigen::Quaterniond& R_WB,
                           const Eigen::Ref<const Eigen::VectorXd>& q_joints,
                           const std::vector<double>& force_N, double dt_s) {
  // The model with the base at the world origin in the IMU's orientation:
  // a foot's frame position is then its offset from the base, in world axes.
  PoseAtOrigin(R_WB, q_joints);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int standing = 0;
  for (std::size_t f = 0; f < foot_frames_.size(); ++f) {
    const Eigen::Vector3d r_W = robot_.FramePose(foot_frames_[f]).translation();
    const bool stands = force_N[f] > config_.contact_force_N;
    if (stands && !contact_[f]) anchor_W_[f] = p_WB_ + r_W;  // lands where the estimate puts it
    contact_[f] = stands;
    if (stands) {
      sum += anchor_W_[f] - r_W;
      ++standing;
    }
  }
  const Eigen::Vector3d previous = p_WB_;
  if (standing > 0) {
    p_WB_ = sum / standing;
    const Eigen::Vector3d v_raw = (p_WB_ - previous) / dt_s;
    const double a = dt_s / (config_.velocity_time_constant_s + dt_s);
    v_WB_ += a * (v_raw - v_WB_);
  } else {
    p_WB_ += v_WB_ * dt_s;
  }
}

}  // namespace wbc::model
