#include "daemon/pose_trajectory.h"

#include <algorithm>

namespace wbc::daemon {

PoseTrajectory::PoseTrajectory(const Eigen::Isometry3d& X_start,
                               const Eigen::Isometry3d& X_goal, double t0_s,
                               double duration_s, TrajectoryProfile profile)
    : X_start_(X_start),
      X_goal_(X_goal),
      quat_start_(X_start.linear()),
      quat_goal_(X_goal.linear()),
      delta_p_(X_goal.translation() - X_start.translation()),
      t0_s_(t0_s),
      duration_s_(std::max(0.0, duration_s)),
      profile_(profile) {
  if (quat_start_.dot(quat_goal_) < 0.0) quat_goal_.coeffs() *= -1.0;  // shortest arc
  const Eigen::AngleAxisd delta(quat_goal_ * quat_start_.conjugate());
  delta_theta_ = delta.axis() * delta.angle();
}

Eigen::Isometry3d PoseTrajectory::Pose(double t_s) const {
  if (t_s >= end_s()) return X_goal_;
  if (t_s <= t0_s_) return X_start_;
  const double s = lcmtypes::SampleProfile(profile_, (t_s - t0_s_) / duration_s_).s;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = X_start_.translation() + s * delta_p_;
  X.linear() = quat_start_.slerp(s, quat_goal_).toRotationMatrix();
  return X;
}

PoseTrajectory::Vector6d PoseTrajectory::Twist(double t_s) const {
  Vector6d twist = Vector6d::Zero();
  if (!Inside(t_s)) return twist;
  const double rate =
      lcmtypes::SampleProfile(profile_, (t_s - t0_s_) / duration_s_).ds / duration_s_;
  twist.head<3>() = rate * delta_p_;
  twist.tail<3>() = rate * delta_theta_;
  return twist;
}

PoseTrajectory::Vector6d PoseTrajectory::Acceleration(double t_s) const {
  Vector6d acceleration = Vector6d::Zero();
  if (!Inside(t_s)) return acceleration;
  const double rate = lcmtypes::SampleProfile(profile_, (t_s - t0_s_) / duration_s_).dds /
                      (duration_s_ * duration_s_);
  acceleration.head<3>() = rate * delta_p_;
  acceleration.tail<3>() = rate * delta_theta_;
  return acceleration;
}

}  // namespace wbc::daemon
