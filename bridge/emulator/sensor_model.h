#pragma once
// What COMAN's hardware measures, sampled from the MuJoCo scene with each
// channel's noise and bias (noise_source.h): joint encoders (quantised),
// joint velocities, joint torque sensors (the applied torque), the 6-axis
// F/T sensors (the bus sign: what the environment applies to the robot,
// sim/state_builder.h) and the IMU (MuJoCo's framequat, gyro and
// accelerometer sensors "<imu>_quat", "<imu>_gyro", "<imu>_accelerometer"
// on the IMU's site). No base pose: a robot does not measure it.

#include <cmath>
#include <cstdint>
#include <string>

#include "bridge/emulator/noise_source.h"
#include "bridge/robot_driver.h"
#include "sim/sim_scene.h"
#include "wbc/robot_state_t.hpp"

namespace wbc::bridge::emulator {

// Every channel's error. The defaults are a modest, realistic robot.
struct SensorNoise {
  // Encoder resolution: 16 bits per turn.
  double encoder_step_rad = 2.0 * M_PI / 65536.0;
  NoiseSpec encoder;                    // rad (an offset is a calibration error)
  NoiseSpec joint_velocity{0.01, 0.0};  // rad/s (differentiated encoders, filtered)
  NoiseSpec joint_torque{0.2, 0.0};     // N m
  NoiseSpec ft_force{1.0, 0.0};         // N, each axis
  NoiseSpec ft_torque{0.05, 0.0};       // N m, each axis
  // IMU orientation: a rotation vector of this error per axis (rad) applied
  // in the IMU frame.
  NoiseSpec imu_orientation{0.002, 0.0};
  NoiseSpec imu_gyro{0.005, 0.0};           // rad/s, each axis
  NoiseSpec imu_accelerometer{0.05, 0.0};   // m/s^2, each axis

  // No noise, no bias, no quantisation (--ideal).
  static SensorNoise Ideal() { return SensorNoise{0.0, {}, {}, {}, {}, {}, {}, {}, {}}; }
};

class SensorModel {
 public:
  // Finds the IMU's three sensors on imu_frame in the scene's model. Throws
  // std::runtime_error naming the scene and the sensor that is missing.
  SensorModel(const sim::SimScene& scene, const std::string& imu_frame, const SensorNoise& noise,
              uint64_t seed);

  // Samples *frame (sized for the scene's joints and F/T sensors) from
  // `truth` (sim::FillRobotState of the scene's current data: joints, torques,
  // wrenches in the bus convention) and the scene's IMU sensors. The frame's
  // seq and robot_time_us are truth's. No allocation.
  void Measure(const wbc::robot_state_t& truth, SensorFrame* frame) noexcept;

 private:
  const sim::SimScene& scene_;
  SensorNoise noise_;
  NoiseSource source_;
  int quat_address_ = -1, gyro_address_ = -1, accelerometer_address_ = -1;  // in sensordata
};

}  // namespace wbc::bridge::emulator
