#include "daemon/trajectory_sequence.h"

namespace wbc::daemon {

void TrajectorySequence::Start(const Eigen::Isometry3d& X_goal, double duration_s,
                               TrajectoryProfile profile, double now_s, double dt_s,
                               const Eigen::Isometry3d& X_held) {
  const double end_s = segment_.end_s();
  joined_ = live_ && segment_.duration_s() > 0.0 && duration_s > 0.0 &&
            end_s <= now_s + kTimeTolerance_s && now_s <= end_s + dt_s + kTimeTolerance_s;
  const double t0_s = joined_ ? end_s : now_s;
  // Running: the pose at now; just ended: the goal (Pose is exactly the goal
  // from the end on); idle: what the task holds.
  const Eigen::Isometry3d X_start = live_ ? segment_.Pose(t0_s) : X_held;
  segment_ = PoseTrajectory(X_start, X_goal, t0_s, duration_s, profile);
  live_ = true;
  last_tick_ = false;
}

bool TrajectorySequence::Sample(double t_s, Target* out) {
  if (!live_) return false;
  if (last_tick_ && t_s > last_tick_s_ + kTimeTolerance_s) {
    // The tick after the last one: hold the goal, at rest.
    out->X = segment_.goal();
    out->twist.setZero();
    out->acceleration.setZero();
    live_ = false;
    return true;
  }
  double t = t_s;
  if (t_s >= segment_.end_s() - kTimeTolerance_s) {
    t = segment_.end_s();  // the last tick samples the end itself
    if (!last_tick_) {
      last_tick_ = true;
      last_tick_s_ = t_s;
    }
  }
  out->X = segment_.Pose(t);
  out->twist = segment_.Twist(t);
  out->acceleration = segment_.Acceleration(t);
  return true;
}

}  // namespace wbc::daemon
