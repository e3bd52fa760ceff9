#include "daemon/state_period_monitor.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wbc::daemon {

StatePeriodMonitor::StatePeriodMonitor(double control_dt_s) : control_dt_s_(control_dt_s) {
  if (!(control_dt_s > 0.0) || !std::isfinite(control_dt_s)) {
    throw std::invalid_argument("StatePeriodMonitor: control_dt must be finite and > 0");
  }
}

std::string StatePeriodMonitor::Observe(int64_t utime_us) {
  const bool advanced = have_last_ && utime_us > last_utime_us_;
  const double period_s = advanced ? (utime_us - last_utime_us_) * 1e-6 : 0.0;
  last_utime_us_ = utime_us;
  have_last_ = true;
  // A restarted clock or a right period: start afresh.
  if (!advanced || std::abs(period_s / control_dt_s_ - 1.0) <= kTolerance) {
    mismatched_ = 0;
    reported_ = false;
    return "";
  }
  if (++mismatched_ < kMismatchedInARow || reported_) return "";
  reported_ = true;
  char text[200];
  std::snprintf(text, sizeof(text),
                "WBC_STATE period %.3g ms (the last of %d in a row more than %.0f %% off), but the "
                "stack's control_dt is %.3g ms: every tick integrates and bounds torques over "
                "control_dt",
                period_s * 1e3, kMismatchedInARow, kTolerance * 100, control_dt_s_ * 1e3);
  return text;
}

}  // namespace wbc::daemon
