#pragma once
// What the emulated robot's joint servos track: the robot's own rule, with
// no bridge-side supervisor behind it.
//   - Before the first valid targets: the home keyframe with default gains
//     (wbc-sim's rule: kp 300 N m/rad, kd 5 N m s/rad on joints whose effort
//     limit is above 10 N m, 20 and 0.5 on the others), no feed-forward.
//   - Valid targets: tracked as they are, tau_limit included.
//   - A gap (no targets for two periods or more: packets lost, or frames
//     the bridge dropped as superseded): q_ref goes on along qd_ref (a
//     first-order hold, as a servo board interpolating between set points
//     does), for up to kExtrapolatedPeriods periods; then qd_ref is 0 and
//     q_ref stays where it got to. Targets one period old are the normal
//     case (they answer the previous period's sensors) and are held as
//     they are.
//   - No valid targets for the timeout: the watchdog holds the last q_ref
//     with qd_ref 0 and tau_ff 0 and the last gains and limits, until the
//     next valid targets.

#include <cstdint>
#include <vector>

#include "bridge/robot_driver.h"
#include "supervisor/joint_reference.h"

namespace wbc::bridge::emulator {

enum class ServoMode { kStartupHold, kTracking, kWatchdogHold };

class ServoReference {
 public:
  // home_q and effort (the actuators' torque limits, N m, > 0) per joint in
  // the bus order; timeout_us > 0 of robot time.
  ServoReference(const std::vector<double>& home_q, const std::vector<double>& effort,
                 int64_t timeout_us);

  // Valid targets received by robot time now_us. False (and nothing
  // changes) when a gain is negative or a tau_limit not positive: the robot
  // refuses them like a corrupt packet. No allocation.
  bool Accept(const JointTargets& targets, int64_t now_us) noexcept;
  static constexpr int kExtrapolatedPeriods = 5;

  // Called once per period of period_us > 0 before the servo runs, after
  // this period's Accept: moves q_ref on along qd_ref through a gap, and
  // starts the watchdog hold when the targets are timeout_us old. True in
  // the period the watchdog starts. No allocation.
  bool Update(int64_t now_us, int64_t period_us) noexcept;

  const supervisor::JointReference& reference() const { return reference_; }
  ServoMode mode() const { return mode_; }
  int64_t watchdog_holds() const { return watchdog_holds_; }  // times it started

 private:
  supervisor::JointReference reference_;
  int64_t timeout_us_;
  int64_t last_targets_us_ = 0;
  ServoMode mode_ = ServoMode::kStartupHold;
  int64_t watchdog_holds_ = 0;
};

}  // namespace wbc::bridge::emulator
