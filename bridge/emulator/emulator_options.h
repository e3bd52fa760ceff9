#pragma once
// Command-line options of wbc-robot-emulator, parsed and validated in one place.

#include <cstdint>
#include <string>
#include <vector>

#include "bridge/emulator/impaired_link.h"
#include "bridge/emulator/sensor_model.h"
#include "sim/joint_servo.h"

namespace wbc::bridge::emulator {

struct EmulatorOptions {
  // MJCF scene; default <data>/mjcf/coman_scene.xml (model/data_path.h).
  std::string mjcf_path;
  // URDF giving the joint order; default <data>/model/coman/coman.urdf.
  std::string urdf_path;
  std::string imu_frame = "imu_link";         // the site of the IMU's sensors
  std::string listen = "127.0.0.1:7800";      // where the targets arrive
  std::string bridge = "127.0.0.1:7801";      // where the sensors go
  double duration_s = 0.0;                    // robot seconds; 0 = until SIGINT/SIGTERM
  int servo_substeps = sim::kDefaultServoSubsteps;  // PD updates per period, >= 1
  double target_timeout_ms = 100.0;           // robot-side watchdog, > 0
  double stand_s = 1.0;                       // robot seconds standing before the link opens
  SensorNoise noise;                          // per channel (sensor_model.h)
  LinkImpairment link;                        // each direction alike
  uint64_t seed = 1;                          // of every noise and loss draw
  std::string truth_path;                     // --truth: the ground-truth CSV, "" = none
  bool help = false;
};

// Parses argv[1..]. --ideal sets every noise, bias, quantisation, latency,
// jitter and loss to 0 where it stands (options after it still apply).
// Throws model::UsageError for an unknown option, a missing or
// malformed value, or a value out of range, naming the option.
EmulatorOptions ParseEmulatorOptions(const std::vector<std::string>& args);

// The --help text.
std::string EmulatorUsage();

}  // namespace wbc::bridge::emulator
