#include "daemon/pose_trajectory.h"

#include <algorithm>

namespace wbc::daemon {

PoseTrajectory::PoseTrajectory(const Eigen::Isometry3d& X_start,
                               const Eigen::Isometry3d& X_goal, double t0_s,
                               double duration_s)
    : X_start_(X_start),
      X_goal_(X_goal),
      quat_start_(X_start.linear()),
      quat_goal_(X_goal.linear()),
      t0_s_(t0_s),
      duration_s_(std::max(0.0, duration_s)) {
  if (quat_start_.dot(quat_goal_) < 0.0) quat_goal_.coeffs() *= -1.0;  // shortest arc
}

double PoseTrajectory::Phase(double t_s) const {
  if (duration_s_ <= 0.0) return t_s >= t0_s_ ? 1.0 : 0.0;
  return std::clamp((t_s - t0_s_) / duration_s_, 0.0, 1.0);
}

Eigen::Isometry3d PoseTrajectory::Pose(double t_s) const {
  const double s = Phase(t_s);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = (1.0 - s) * X_start_.translation() + s * X_goal_.translation();
  X.linear() = quat_start_.slerp(s, quat_goal_).toRotationMatrix();
  return X;
}

Eigen::Matrix<double, 6, 1> PoseTrajectory::Twist(double t_s) const {
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
  if (duration_s_ <= 0.0 || t_s < t0_s_ || t_s >= t0_s_ + duration_s_) return twist;
  twist.head<3>() = (X_goal_.translation() - X_start_.translation()) / duration_s_;
  const Eigen::AngleAxisd delta(quat_goal_ * quat_start_.conjugate());
  twist.tail<3>() = delta.axis() * delta.angle() / duration_s_;
  return twist;
}

}  // namespace wbc::daemon
