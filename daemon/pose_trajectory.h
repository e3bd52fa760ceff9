#pragma once
// A straight-line Cartesian trajectory between two poses: position linearly
// interpolated, orientation by slerp, both with a constant rate over
// [t0, t0 + duration] (the paper's linear hand trajectories), held after.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wbc::daemon {

class PoseTrajectory {
 public:
  PoseTrajectory() = default;
  // From X_start to X_goal, starting at t0_s, lasting duration_s (>= 0; 0
  // jumps to the goal at t0_s).
  PoseTrajectory(const Eigen::Isometry3d& X_start, const Eigen::Isometry3d& X_goal,
                 double t0_s, double duration_s);

  // Pose at t_s.
  Eigen::Isometry3d Pose(double t_s) const;
  // Feed-forward twist [linear; angular] at t_s (zero outside the motion).
  Eigen::Matrix<double, 6, 1> Twist(double t_s) const;
  bool Finished(double t_s) const { return t_s >= t0_s_ + duration_s_; }
  const Eigen::Isometry3d& goal() const { return X_goal_; }

 private:
  double Phase(double t_s) const;

  Eigen::Isometry3d X_start_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_goal_ = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond quat_start_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond quat_goal_ = Eigen::Quaterniond::Identity();
  double t0_s_ = 0.0;
  double duration_s_ = 0.0;
};

}  // namespace wbc::daemon
