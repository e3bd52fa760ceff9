#pragma once
// Command-line options of wbc-hwbridge, parsed and validated in one place.

#include <cstdint>
#include <string>
#include <vector>

#include "bridge/sensor_state.h"
#include "model/command_line.h"
#include "supervisor/supervisor_options.h"

namespace wbc::bridge {

struct BridgeOptions {
  std::string driver = "udp";
  // udp: where the robot's sensor packets arrive, where the targets go.
  std::string listen_address = "127.0.0.1:7801";
  std::string robot_address = "127.0.0.1:7800";
  // The robot's model (joint order, F/T frames from the SRDF, the
  // estimator's kinematics); defaults in the data directory.
  std::string urdf_path, srdf_path, mjcf_path;
  std::string imu_frame = "imu_link";
  double period_ms = 1.0;  // the robot's period, > 0
  // The base estimate's feet, contact threshold and filters.
  SensorState::Config estimator{{{"l_sole", "l_leg_ft"}, {"r_sole", "r_leg_ft"}}};
  // After publishing a state, how long to wait for the command answering
  // it before sending the supervisor's reference as it is, ms, > 0.
  double command_wait_ms = 0.8;
  double link_timeout_ms = 20.0;  // no frame for this long: the link is down, > 0
  supervisor::SupervisorOptions supervisor;
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string channel_prefix = "WBC_";
  int64_t session = 0;  // --session: every state's robot_state_t.session; 0: drawn at random
  double duration_s = 0.0;  // wall seconds, >= 0; 0 = until SIGINT/SIGTERM
  bool help = false;
};

// Parses argv[1..]. Throws model::UsageError naming the option and what it
// expects.
BridgeOptions ParseBridgeOptions(const std::vector<std::string>& args);

// The --help text.
std::string BridgeUsage();

}  // namespace wbc::bridge
