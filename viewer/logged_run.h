#pragma once
// A run as an LCM log recorded it (wbc-scenario's RUN.lcmlog, lcm-logger's
// files): its robot states on simulated time, each with the torque limits
// the daemon reported for it, for replaying into a RobotScene.
//
// t = 0 is the first state the daemon answered (the first WBC_STATUS's
// state_seq), as wbc-scenario defines it; the run ends at the last state
// answered. A log with no status starts at its first state and ends at its
// last. States whose utime goes back (another sender, a restarted sim) are
// left out and counted.

#include <map>
#include <string>
#include <vector>

#include "viewer/robot_scene.h"
#include "wbc/controller_status_t.hpp"
#include "wbc/robot_state_t.hpp"
#include "wbc/task_reference_t.hpp"

namespace wbc::viewer {

// Joint -> the torque constraint's nominal limit, N m (the larger magnitude
// of a status's tau_limit_min and tau_limit_max).
using TorqueLimits = std::map<std::string, double>;

// Takes the limits a status reports.
void NoteTorqueLimits(const wbc::controller_status_t& status, TorqueLimits* limits);

// |tau| / limit of each joint of `state` that has a limit.
std::vector<JointLoad> JointLoads(const wbc::robot_state_t& state, const TorqueLimits& limits);

// Per joint the status's torque rows are in force on: tau_predicted against
// the bound in force on its side (tau_max when >= 0, tau_min when below).
std::vector<JointLoad> PredictedLoads(const wbc::controller_status_t& status);

struct LoggedState {
  double t_s = 0.0;  // simulated time since t = 0
  wbc::robot_state_t state;
  // Against the limits of the status that answered the state (before it
  // came: of the latest status); none before the first status.
  std::vector<JointLoad> loads;
  // The answering status's PredictedLoads (empty until it came).
  std::vector<JointLoad> predicted;
};

// A WBC_REFERENCE of the log, at the time of the latest state before it.
struct LoggedReference {
  double t_s = 0.0;
  wbc::task_reference_t reference;
};

struct LoggedRun {
  std::string name;
  std::vector<LoggedState> states;
  std::vector<LoggedReference> references;  // in the log's order
  int out_of_order = 0;  // states left out: utime not above the previous one

  double duration_s() const { return states.empty() ? 0.0 : states.back().t_s; }
  // The last state at or before t_s (the first one before t = 0).
  const LoggedState& At(double t_s) const;
};

// Reads PREFIX STATE, PREFIX STATUS and PREFIX REFERENCE from the log. Throws
// std::runtime_error naming the file when it cannot be read or holds no
// state.
LoggedRun ReadLoggedRun(const std::string& path, const std::string& channel_prefix,
                        const std::string& name);

}  // namespace wbc::viewer
