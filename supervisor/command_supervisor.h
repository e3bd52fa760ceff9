#pragma once
// The sim's command watchdog: which joint reference the PD law tracks, given
// the accepted commands and their age in simulated time.
//
//   no command yet ........ kStartup: hold the home pose, default gains
//   MODE_TRACK ............ kTrack: the command's q_ref, qd_ref, tau_ff, kp, kd,
//                           q_ref clamped into the joint limits and to within
//                           v_max dt of the position reference before it
//                           (the measured position for the first), counted
//   every command ......... kp, kd, tau_ff clamped into the configured bounds
//                           (counted); the applied torque bounded by
//                           tau_limit in every mode
//   MODE_HOLD ............. kHold: the last accepted position reference (the
//                           measured position when there is none), qd_ref 0,
//                           tau_ff 0, the command's kp, kd
//   MODE_DAMP ............. kDamp: kp 0, qd_ref 0, tau_ff 0, the command's kd
//   age > expiry .......... kExpiredHold: PD to the position reference in
//                           force (measured position if none), qd_ref 0,
//                           tau_ff 0, the last gains (default gains for a
//                           joint whose last kp, kd was 0), for as long as
//                           no command comes: a position-controlled humanoid
//                           stands while it holds, and falls if it damps
//   kDamp, then expiry .... kExpiredDamp: kp 0 (it never re-stiffens)
//   fallen ................ kFallenDamp: kp 0, qd_ref 0, tau_ff 0, the last
//                           kd (default where 0), latched: commands are
//                           ignored from then on (SetFallen, from a
//                           FallDetector)
//   e-stop ................ kEstopDamp: as kFallenDamp, latched until
//                           ResetEstop, which holds the measured position
//                           with the default gains (kStartup's rule) until
//                           the next command; a fall outranks both
// A new accepted command ends an expired period. Age = now - the sim time at
// which the last command was accepted.

#include <cstdint>
#include <optional>
#include <vector>

#include "supervisor/command_key.h"
#include "supervisor/joint_reference.h"
#include "wbc/joint_command_t.hpp"
#include "wbc/supervisor_status_t.hpp"

namespace wbc::supervisor {

struct SupervisorConfig {
  int64_t expiry_us = 50000;       // command expiry, simulated us, > 0
  std::vector<double> home_q;      // startup position reference, rad (n x 1)
  std::vector<double> default_kp;  // startup / fallback gains, N m/rad (n x 1)
  std::vector<double> default_kd;  // N m s/rad (n x 1)
  // Joint limits for MODE_TRACK's q_ref (n x 1 each, or empty: no clamp):
  // position, rad, and speed, rad/s, over one period of dt_s (> 0).
  std::vector<double> q_min, q_max, v_max;
  double dt_s = 0.001;
  // Bounds on every accepted command's gains and feed-forward (n x 1 each,
  // or all empty: none): kp <= kp_max, kd <= kd_max, |tau_ff| <= tau_ff_max.
  std::vector<double> kp_max, kd_max, tau_ff_max;
  // The applied torque's bound, N m (n x 1, or empty: the actuator's alone),
  // the reference's tau_limit whatever the mode.
  std::vector<double> tau_limit;
  // The commands' key (--key), or none. Not the supervisor's own: it rides
  // here from SupervisorOptions to the RobotBus, whose CommandInbox takes
  // only commands signed with it.
  std::optional<CommandKey> command_key;
};

enum class SupervisorMode {
  kStartup,
  kTrack,
  kHold,
  kDamp,
  kExpiredHold,
  kExpiredDamp,
  kFallenDamp,
  kEstopDamp,
};

const char* SupervisorModeName(SupervisorMode mode) noexcept;
// supervisor_status_t's MODE_ constant of a mode.
int8_t SupervisorModeCode(SupervisorMode mode) noexcept;

// The command's q_ref, qd_ref, tau_ff, kp and kd into ref, joint by joint.
// Precondition: both have ref->size() joints in the same order (a command
// CheckCommand accepted). No allocation.
void CopyCommandToReference(const wbc::joint_command_t& cmd, JointReference* ref) noexcept;

class CommandSupervisor {
 public:
  // Throws std::invalid_argument when the arrays differ in size or a time or
  // gain is out of range.
  explicit CommandSupervisor(SupervisorConfig config);

  // Takes a command that CheckCommand() accepted, received at now_us.
  // q_measured (n x 1): the current joint positions, rad.
  // No allocation.
  void Accept(const wbc::joint_command_t& cmd, int64_t now_us,
              const double* q_measured) noexcept;

  // Advances the watchdog to now_us (non-decreasing) and returns the
  // reference to apply this step. No allocation.
  const JointReference& Update(int64_t now_us, const double* q_measured) noexcept;

  // The robot has fallen: damp from now on, whatever comes. No allocation.
  void SetFallen(const double* q_measured) noexcept;
  // A soft e-stop: damp, latched until ResetEstop. No allocation.
  void SetEstop(const double* q_measured) noexcept;
  // Releases an e-stop (not a fall): hold q_measured with the default gains
  // until a command comes. No allocation.
  void ResetEstop(const double* q_measured) noexcept;
  // Commands that arrived while fallen or e-stopped (ignored).
  int64_t ignored_commands() const { return ignored_commands_; }
  // MODE_TRACK commands whose q_ref was clamped, and the joints clamped.
  int64_t clamped_commands() const { return clamped_commands_; }
  int64_t clamped_joints() const { return clamped_joints_; }
  // Commands whose kp, kd or tau_ff was clamped into the configured bounds.
  int64_t clamped_gains() const { return clamped_gains_; }
  int64_t estops() const { return estops_; }

  SupervisorMode mode() const { return mode_; }
  int64_t expiry_us() const { return config_.expiry_us; }
  const JointReference& reference() const { return reference_; }
  // Number of times a command expired (entries into kExpiredHold/Damp).
  int64_t expired_periods() const { return expired_periods_; }

 private:
  void SetPositionReference(const double* q) noexcept;

  SupervisorConfig config_;
  JointReference reference_;
  std::vector<double> previous_q_;  // (n) scratch: the position reference before a command
  SupervisorMode mode_ = SupervisorMode::kStartup;
  bool have_position_ref_ = false;  // reference_.q_ref is a position to hold
  int64_t last_accept_us_ = 0;
  int64_t expired_periods_ = 0;
  void Damp(SupervisorMode mode, const double* q_measured) noexcept;

  // kp, kd, tau_ff into the configured bounds. No allocation.
  void ClampGains() noexcept;
  // q_ref into the limits and within v_max dt of `previous`. No allocation.
  void ClampPositionReference(const double* previous) noexcept;

  int64_t ignored_commands_ = 0;
  int64_t clamped_commands_ = 0;
  int64_t clamped_joints_ = 0;
  int64_t clamped_gains_ = 0;
  int64_t estops_ = 0;
};

}  // namespace wbc::supervisor
