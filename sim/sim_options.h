#pragma once
// Command-line options of wbc-sim, parsed and validated in one place.

#include <cstdint>
#include <string>
#include <vector>

#include "supervisor/supervisor_options.h"
#include "sim/joint_servo.h"

namespace wbc::sim {

enum class StepMode {
  kRealtime,  // sleep to the wall clock, one step per timestep
  kFast,      // step as fast as possible
  kLockstep,  // publish state, wait for the command answering it, then step
};

struct SimOptions {
  // MJCF scene; default <data>/mjcf/coman_scene.xml (model/data_path.h).
  std::string mjcf_path;
  // URDF giving the bus joint order; default <data>/model/coman/coman.urdf.
  std::string urdf_path;
  StepMode mode = StepMode::kRealtime;
  double lockstep_timeout_ms = 100.0;  // wall ms to wait per state, > 0
  // Lockstep only: also wait for <prefix>STATE_ACK naming each state.
  bool lockstep_ack = false;
  int servo_substeps = kDefaultServoSubsteps;  // PD updates per period, >= 1
  supervisor::SupervisorOptions supervisor;   // expiry, falls, gains, bounds
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string channel_prefix = "WBC_";
  int64_t session = 0;  // --session: every state's robot_state_t.session; 0: drawn at random
  double duration_s = 0.0;  // simulated seconds, >= 0; 0 = until SIGINT/SIGTERM
  bool help = false;
};

using model::UsageError;

// Parses argv[1..] (args excludes the program name). At most one of
// --realtime, --fast, --lockstep. Throws UsageError for an unknown option, a
// missing or malformed value, a value out of range, two modes, or
// --lockstep-ack without --lockstep.
SimOptions ParseSimOptions(const std::vector<std::string>& args);

// The --help text.
std::string SimUsage();

}  // namespace wbc::sim
