#pragma once
// The safety supervisor's command-line options, one set for wbc-sim and
// wbc-hwbridge: command expiry, fall limits, default gains, bounds on the
// commands' gains and feed-forward, per-joint torque limits, the commands'
// key.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/command_line.h"
#include "model/robot_description.h"
#include "supervisor/command_key.h"
#include "supervisor/command_supervisor.h"
#include "supervisor/fall_detector.h"

namespace wbc::supervisor {

struct SupervisorOptions {
  double command_expiry_ms = 50.0;  // robot time, > 0
  FallLimits fall;
  // Default (startup / fallback) gains: "large" joints have an effort limit
  // above 10 N m (COMAN's 50 N m joints), "small" ones the rest (5 N m).
  double hold_kp_large = 300.0;  // N m/rad, >= 0
  double hold_kd_large = 5.0;    // N m s/rad, >= 0
  double hold_kp_small = 20.0;
  double hold_kd_small = 0.5;
  // Bounds on every command: kp, kd (all joints), |tau_ff| as a fraction of
  // the joint's effort limit.
  double kp_max = 5000.0;      // N m/rad, >= 0
  double kd_max = 100.0;       // N m s/rad, >= 0
  double tau_ff_fraction = 1.0;  // of the effort limit, >= 0
  // --torque-limit JOINT=NM: the applied torque's bound (else the effort's).
  std::vector<std::pair<std::string, double>> torque_limits;
  // --key FILE, read when parsed: only commands signed with it are taken.
  std::optional<CommandKey> key;
};

// If the cursor's current option is one of the supervisor's, parses it
// (and its value) into *options and returns true; false otherwise. Throws
// model::UsageError for a bad value (and a bad --key file, with the reason:
// the programs exit 2 before they start).
bool ParseSupervisorOption(model::ArgumentCursor& args, SupervisorOptions* options);

// The options' --help lines.
std::string SupervisorOptionsUsage();

// The supervisor's configuration for `robot` (its joints in the bus order)
// at a control period of dt_s: home_q is the start position reference.
// Throws model::UsageError for a --torque-limit naming no joint of robot.
SupervisorConfig MakeSupervisorConfig(const SupervisorOptions& options,
                                      const model::RobotDescription& robot,
                                      std::vector<double> home_q, double dt_s);

}  // namespace wbc::supervisor
