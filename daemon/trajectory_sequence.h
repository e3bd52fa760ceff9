#pragma once
// The Cartesian reference of one task: a sequence of PoseTrajectory segments
// sampled once per control tick, and the rule that joins a new segment to
// the one before it. Pure (no robot, no task): the controller sets the
// task's target from Sample().
//
// Sampling. A segment is sampled at the tick time t while t < end. The first
// tick at or after its end, its *last tick*, samples it at its end: the goal
// pose with the twist the segment ends with (linear: (p1 - p0) / T; minimum
// jerk: zero). The next tick holds the goal with zero twist and
// acceleration, and the sequence is idle (Sample returns false) until the
// next Start. A segment followed by nothing thus stops one tick after its
// end; one followed by another at its last tick hands its final twist
// straight to the next one's first sample, with no zero tick between.
//
// Hand-over. A reference handled at now_s (the time of the latest tick: the
// daemon applies references between ticks) starts a segment to X_goal:
//   1. running: the current segment ends after now. The new segment starts
//      at now from the current segment's pose at now (it replaces it midway).
//   2. just ended: the current segment is a move (duration > 0), so is the
//      new one, the current one ended at or before now, at most dt_s ago,
//      and its hold tick has not come yet (now is its last tick, or its last
//      tick is still to come). The new segment starts at the current one's
//      end time from its goal: the two join in time and space.
//   3. otherwise (nothing before, a zero-duration pose, or a move that ended
//      longer ago): the new segment starts at now from the held pose (the
//      current segment's goal, or X_held when the sequence is idle).
// The reference, as a function of time, is continuous in all three cases.
// In case 2 with now after the end (the end fell between two ticks), the
// tick at now sampled the old segment's goal, and the next tick samples the
// new segment at (next tick - end), up to two periods along it instead of
// one: the reference catches up the time the new segment started before its
// message came, at most one period of its motion.
//
// Times closer than kTimeTolerance_s are equal: state times are whole
// microseconds converted to seconds, and the end t0 + T of a segment that
// starts at a tick and lasts a whole number of periods lands on a tick only
// up to rounding.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "daemon/pose_trajectory.h"

namespace wbc::daemon {

// Half the state clock's resolution (1 us): two state times are never
// confused, and the rounding of seconds since the Unix epoch in a double
// (2.4e-7 s) stays below it.
inline constexpr double kTimeTolerance_s = 0.5e-6;

class TrajectorySequence {
 public:
  using Vector6d = PoseTrajectory::Vector6d;

  // What a tick sets on the task.
  struct Target {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // target pose
    Vector6d twist = Vector6d::Zero();         // [v; w], m/s, rad/s
    Vector6d acceleration = Vector6d::Zero();  // [a; alpha], m/s^2, rad/s^2
  };

  // Starts a segment to X_goal lasting duration_s (>= 0) with `profile`, for
  // a reference handled at now_s, with control period dt_s (> 0); X_held is
  // the task's current target (or its pose when it has none), where the
  // segment starts when the sequence is idle. See the hand-over rule above.
  void Start(const Eigen::Isometry3d& X_goal, double duration_s, TrajectoryProfile profile,
             double now_s, double dt_s, const Eigen::Isometry3d& X_held);

  // The target of the tick at t_s (non-decreasing from call to call); false,
  // leaving *out untouched, when the sequence is idle.
  bool Sample(double t_s, Target* out);

  bool idle() const { return !live_; }
  // The latest segment (default-constructed before the first Start).
  const PoseTrajectory& segment() const { return segment_; }
  // Whether the latest Start joined the segment before it (case 2).
  bool joined() const { return joined_; }

 private:
  PoseTrajectory segment_;
  bool live_ = false;       // Sample sets targets (until the hold tick)
  bool last_tick_ = false;  // the last tick of segment_ has been sampled
  double last_tick_s_ = 0.0;
  bool joined_ = false;
};

}  // namespace wbc::daemon
