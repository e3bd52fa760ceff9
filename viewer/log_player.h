#pragma once
// Plays a LoggedRun on its own simulated time: a clock that advances by
// wall time times the speed, pauses, steps one state, and restarts. Pure:
// the caller passes the wall time elapsed.

#include "viewer/logged_run.h"
#include "viewer/task_targets.h"

namespace wbc::viewer {

class LogPlayer {
 public:
  explicit LogPlayer(const LoggedRun& run, double speed = 1.0) : run_(run), speed_(speed) {}

  // Advances the clock by wall_s * speed unless paused; it stops at the end.
  void Advance(double wall_s);
  void TogglePause() { paused_ = !paused_; }
  // Pauses and moves to the next state.
  void Step();
  void Restart() { t_s_ = 0.0; }
  // Moves the clock to t_s (clamped to the run).
  void Seek(double t_s);
  void SetSpeed(double speed) { speed_ = speed; }

  double t_s() const { return t_s_; }
  double speed() const { return speed_; }
  bool paused() const { return paused_; }
  bool at_end() const { return t_s_ >= run_.duration_s(); }
  const LoggedState& Current() const { return run_.At(t_s_); }
  // The targets of the references sent up to now (each task's latest).
  TaskTargets Targets(std::map<std::string, std::string> base_links) const;

 private:
  const LoggedRun& run_;
  double speed_;
  double t_s_ = 0.0;
  bool paused_ = false;
};

}  // namespace wbc::viewer
