#pragma once
// Watches the measured states' clock against the stack's control period.
// The stack integrates and bounds the torques over one control_dt per tick
// (eq. 7-8 of the reference paper), so a state stream at another rate (a
// simulator with another timestep, a bridge at 500 Hz) makes every tick
// wrong without any single message being bad. One tick per state message
// must therefore mean one state per control_dt.

#include <cstdint>
#include <string>

namespace wbc::daemon {

class StatePeriodMonitor {
 public:
  // A period counts as wrong outside [1 - kTolerance, 1 + kTolerance]
  // control_dt; kMismatchedInARow wrong ones in a row are reported (single
  // late or lost messages are not).
  static constexpr double kTolerance = 0.25;
  static constexpr int kMismatchedInARow = 100;

  // control_dt_s > 0. Throws std::invalid_argument otherwise.
  explicit StatePeriodMonitor(double control_dt_s);

  // Feeds the utime (us) of the next accepted state. Returns a fault text
  // once when the period has been wrong kMismatchedInARow states in a row,
  // and "" otherwise; after a right period it may report again. A clock
  // that does not advance (a restarted source) starts afresh: the count
  // restarts and a wrong period is reported again.
  std::string Observe(int64_t utime_us);

 private:
  double control_dt_s_;
  int64_t last_utime_us_ = 0;
  bool have_last_ = false;
  int mismatched_ = 0;
  bool reported_ = false;
};

}  // namespace wbc::daemon
