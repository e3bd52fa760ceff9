#pragma once
// Plays a run's steps against simulated time: at each tick it starts the
// steps that are due, turns them into task_reference_t messages for the
// daemon, records marks, and keeps the runner's own copy of each tracked
// task's reference (the straight line the daemon is asked to follow), from
// which the task errors are computed. Pure: no LCM, no clock; the runner
// publishes what Advance() returns.
//
// Reference of a tracked task after a move started at t0 from p0 to p1 over
// T seconds with the step's profile: p(t) = p0 + s(clamp((t - t0) / T, 0, 1))
// (p1 - p0), s from lcmtypes/trajectory_profile.h, the function the daemon
// uses. A move starts now from the current reference, or from the measured
// pose when the task has had none (the daemon starts "from the current
// target"; before the first reference that is the pose it holds, which the
// measured pose approximates). As in the daemon's hand-over
// (daemon/trajectory_sequence.h), a move that follows a move of the task
// which ended after the previous tick and by this one starts at that move's
// end time from its target. Orientation: the step's, or the current
// reference's, or the measured one; along a move the reference orientation
// is the slerp from where the move starts to it.
//
// Settle: the step completes at the first tick at which every joint speed
// and the base speed have been < speed_tol at every tick of the last
// window_s, all of them at or after min_s into the step (so at the
// earliest min_s + window_s). If that has not happened by max_s the run
// aborts: aborted() turns true with the largest speed over the last
// window_s and where it was.

#include <deque>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "scenario/scenario_config.h"
#include "wbc/task_reference_t.hpp"

namespace wbc::scenario {

// What the player reads at a tick.
struct Observation {
  double t_s = 0.0;  // simulated time since t = 0, s
  // Measured X_BD of each tracked task (distal frame in the task's base
  // frame), TrackedTask order.
  std::vector<Eigen::Isometry3d> task_pose;
  // Speeds low-passed as the scenario says (scenario/settle_speeds.h):
  double max_joint_speed = 0.0;  // max_j |qd_j|, rad/s
  std::string fastest_joint;     // the j of max_joint_speed (messages)
  double base_speed = 0.0;       // |base linear velocity|, m/s
};

class ScenarioPlayer {
 public:
  // steps: the setup steps followed by the run's steps. Precondition: the
  // steps were validated (ValidateScenario), so moved tasks are tracked.
  ScenarioPlayer(std::vector<TrackedTask> tasks, std::vector<Step> steps);

  // Starts and completes the steps due at obs.t_s (several immediate steps
  // can run in one tick) and appends the references to publish to *out
  // (utime left 0 for the caller to stamp). Call once per tick with
  // non-decreasing t_s. Returns true when every step has completed; false
  // (and nothing more happens) once aborted.
  // Throws std::invalid_argument when obs.task_pose has the wrong size.
  bool Advance(const Observation& obs, std::vector<wbc::task_reference_t>* out);

  bool done() const { return next_ >= static_cast<int>(steps_.size()); }
  // A step failed (a settle that did not settle by max_s); the run must
  // stop. abort_reason(): "runs[0].steps[0] (settle): did not settle
  // within max_s = 1 s: the largest speed over the last 0.3 s was 0.0213
  // rad/s at LKneeSag (speed_tol 0.01)".
  bool aborted() const { return !abort_reason_.empty(); }
  const std::string& abort_reason() const { return abort_reason_; }
  // Marks set so far: NAME at a step's start, NAME.end at its completion.
  const std::map<std::string, double>& marks() const { return marks_; }
  // Index of the step being played (== number of steps when done).
  int current_step() const { return next_; }

  // The runner's reference position of tracked task `task` at t_s (m, task
  // base frame), along the task's latest move (so t_s at or after that
  // move's start: the current tick); NaN components when no reference was
  // set yet.
  Eigen::Vector3d ReferencePosition(int task, double t_s) const;
  // Its orientation: the slerp from the orientation the move started from
  // to its target with the move's s(tau), as the daemon's PoseTrajectory;
  // NaN coefficients when no reference was set yet.
  Eigen::Quaterniond ReferenceOrientation(int task, double t_s) const;

 private:
  struct TaskReference {
    bool valid = false;
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    Eigen::Quaterniond start_orientation = Eigen::Quaterniond::Identity();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // the target's
    double t0_s = 0.0;
    double duration_s = 0.0;
    lcmtypes::TrajectoryProfile profile = lcmtypes::TrajectoryProfile::kLinear;
  };
  void Start(const Step& step, const Observation& obs, std::vector<wbc::task_reference_t>* out);
  bool Completed(const Step& step, const Observation& obs);
  // Settle: records the tick's speeds; true when still for the window.
  bool Settled(const Step& step, const Observation& obs);
  int TaskIndex(const std::string& name) const;
  void SetTarget(int task, const Observation& obs, const Eigen::Vector3d* absolute,
                 const Eigen::Vector3d* offset, const Step& step, double duration_s,
                 std::vector<wbc::task_reference_t>* out, int8_t kind);

  std::vector<TrackedTask> tasks_;
  std::vector<Step> steps_;
  std::vector<TaskReference> refs_;
  std::map<std::string, double> marks_;
  int next_ = 0;
  bool started_ = false;  // steps_[next_] has started
  double step_t0_s_ = 0.0;
  // Settle: since when (s) every tick has been still, NaN when the last
  // was not (or the step is before min_s); the speeds of the step's recent
  // ticks: t_s, the largest speed, where ("LKneeSag", "the base").
  double still_since_s_ = std::numeric_limits<double>::quiet_NaN();
  struct Speed {
    double t_s;
    double speed;
    std::string where;
    bool base;
  };
  std::deque<Speed> speeds_;
  std::string abort_reason_;
  // t_s of the previous Advance (the tick before the current one).
  double previous_t_s_ = -std::numeric_limits<double>::infinity();
};

}  // namespace wbc::scenario
