#pragma once
// Command-line options of wbc-sim, parsed and validated in one place.

#include <stdexcept>
#include <string>
#include <vector>

#include "supervisor/fall_detector.h"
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
  double command_expiry_ms = 50.0;     // simulated ms, > 0
  supervisor::FallLimits fall;                     // when the robot counts as fallen
  int servo_substeps = kDefaultServoSubsteps;  // PD updates per period, >= 1
  // Default (startup / fallback) gains: "large" joints have an effort limit
  // above 10 N m (COMAN's 50 N m joints), "small" ones the rest (5 N m).
  double hold_kp_large = 300.0;  // N m/rad, >= 0
  double hold_kd_large = 5.0;    // N m s/rad, >= 0
  double hold_kp_small = 20.0;
  double hold_kd_small = 0.5;
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string channel_prefix = "WBC_";
  double duration_s = 0.0;  // simulated seconds, >= 0; 0 = until SIGINT/SIGTERM
  bool help = false;
};

// Bad command line: the message says which option and what is expected.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Parses argv[1..] (args excludes the program name). At most one of
// --realtime, --fast, --lockstep. Throws UsageError for an unknown option, a
// missing or malformed value, a value out of range, two modes, or
// --lockstep-ack without --lockstep.
SimOptions ParseSimOptions(const std::vector<std::string>& args);

// The --help text.
std::string SimUsage();

}  // namespace wbc::sim
