#pragma once
// A straight-line Cartesian trajectory between two poses over [t0, t0 + T]:
// position along the line, orientation by slerp, both at the fraction
// s(tau), tau = (t - t0) / T, of a time-scaling profile
// (lcmtypes/trajectory_profile.h: linear, the paper's constant-rate hand
// trajectories, or minimum jerk); held at the goal after.
//
//   p(t) = p0 + s (p1 - p0),        R(t) = exp(s theta [a]_x) R0
//   v(t) = (s' / T) (p1 - p0),      w(t) = (s' / T) theta a
//   a(t) = (s'' / T^2) (p1 - p0),   alpha(t) = (s'' / T^2) theta a
//
// with theta a the rotation vector of R1 R0^T (shortest arc). The twist and
// acceleration are those of the closed interval [t0, t0 + T] (one-sided at
// its ends: the linear profile's twist is (p1 - p0) / T at t0 + T too) and
// zero outside it, so a sample at the end time carries the velocity the
// motion ends with.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lcmtypes/trajectory_profile.h"

namespace wbc::daemon {

using TrajectoryProfile = lcmtypes::TrajectoryProfile;

class PoseTrajectory {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  PoseTrajectory() = default;
  // From X_start to X_goal, starting at t0_s, lasting duration_s (>= 0; 0
  // jumps to the goal at t0_s, with zero twist).
  PoseTrajectory(const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                 double t0_s, double duration_s,
                 TrajectoryProfile profile = TrajectoryProfile::kLinear);

  // Pose at t_s (exactly X_start before t0, exactly X_goal from end_s() on).
  Eigen::Isometry3d Pose(double t_s) const;
  // Feed-forward twist [linear; angular] at t_s, m/s and rad/s in the poses'
  // frame (zero outside [t0, end]).
  Vector6d Twist(double t_s) const;
  // Feed-forward acceleration [linear; angular] at t_s, m/s^2 and rad/s^2
  // (zero outside [t0, end]; the linear profile's is zero everywhere).
  Vector6d Acceleration(double t_s) const;

  double t0_s() const { return t0_s_; }
  double duration_s() const { return duration_s_; }
  double end_s() const { return t0_s_ + duration_s_; }
  TrajectoryProfile profile() const { return profile_; }
  const Eigen::Isometry3d& start() const { return X_start_; }
  const Eigen::Isometry3d& goal() const { return X_goal_; }

 private:
  bool Inside(double t_s) const { return duration_s_ > 0.0 && t_s >= t0_s_ && t_s <= end_s(); }

  Eigen::Isometry3d X_start_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_goal_ = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond quat_start_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond quat_goal_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d delta_p_ = Eigen::Vector3d::Zero();      // p1 - p0, m
  Eigen::Vector3d delta_theta_ = Eigen::Vector3d::Zero();  // theta a, rad
  double t0_s_ = 0.0;
  double duration_s_ = 0.0;
  TrajectoryProfile profile_ = TrajectoryProfile::kLinear;
};

}  // namespace wbc::daemon
