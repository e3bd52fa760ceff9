#include "bridge/emulator/servo_reference.h"

#include <algorithm>

namespace wbc::bridge::emulator {
namespace {

// wbc-sim's default gains (--hold-kp, --hold-kd and their -small forms).
constexpr double kLargeJointEffort = 10.0;  // N m
constexpr double kLargeKp = 300.0, kLargeKd = 5.0, kSmallKp = 20.0, kSmallKd = 0.5;

bool AllAtLeast(const std::vector<double>& values, double min, bool inclusive) {
  return std::all_of(values.begin(), values.end(),
                     [&](double v) { return inclusive ? v >= min : v > min; });
}

}  // namespace

ServoReference::ServoReference(const std::vector<double>& home_q,
                               const std::vector<double>& effort, int64_t timeout_us)
    : timeout_us_(timeout_us) {
  reference_.Resize(static_cast<int>(home_q.size()));
  reference_.q_ref = home_q;
  for (std::size_t i = 0; i < home_q.size(); ++i) {
    const bool large = effort[i] > kLargeJointEffort;
    reference_.kp[i] = large ? kLargeKp : kSmallKp;
    reference_.kd[i] = large ? kLargeKd : kSmallKd;
  }
}

bool ServoReference::Accept(const JointTargets& targets, int64_t now_us) noexcept {
  if (!AllAtLeast(targets.kp, 0.0, true) || !AllAtLeast(targets.kd, 0.0, true) ||
      !AllAtLeast(targets.tau_limit, 0.0, false))
    return false;
  // Same sizes: the copies reuse the reference's storage.
  reference_.q_ref = targets.q_ref;
  reference_.qd_ref = targets.qd_ref;
  reference_.tau_ff = targets.tau_ff;
  reference_.kp = targets.kp;
  reference_.kd = targets.kd;
  reference_.tau_limit = targets.tau_limit;
  last_targets_us_ = now_us;
  mode_ = ServoMode::kTracking;
  return true;
}

bool ServoReference::Update(int64_t now_us, int64_t period_us) noexcept {
  if (mode_ != ServoMode::kTracking) return false;
  const int64_t age_us = now_us - last_targets_us_;
  if (age_us >= 2 * period_us && age_us < timeout_us_) {
    const bool extrapolate = age_us <= (kExtrapolatedPeriods + 1) * period_us;
    const double dt_s = 1e-6 * static_cast<double>(period_us);
    for (int i = 0; i < reference_.size(); ++i) {
      if (extrapolate) reference_.q_ref[i] += reference_.qd_ref[i] * dt_s;
      else reference_.qd_ref[i] = 0.0;
    }
  }
  if (age_us < timeout_us_) return false;
  std::fill(reference_.qd_ref.begin(), reference_.qd_ref.end(), 0.0);
  std::fill(reference_.tau_ff.begin(), reference_.tau_ff.end(), 0.0);
  mode_ = ServoMode::kWatchdogHold;
  ++watchdog_holds_;
  return true;
}

}  // namespace wbc::bridge::emulator
