#pragma once
// What wbc-hwbridge needs from a robot: the driver interface. A driver owns
// the link to the robot's low-level side (a UDP socket, an EtherCAT master,
// a vendor SDK); the bridge above it speaks the bus (the same channels and
// types as wbc-sim) and runs the safety supervisor. bridge/README.md says how
// to write one.
//
// Units and frames follow the bus (docs/architecture.md, Conventions): joint
// arrays in the description's joint order, rad, rad/s, N m; F/T wrenches are
// what the environment applies to the robot, about the sensor frame's origin,
// in its axes; the IMU's readings are those of its own frame.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace wbc::bridge {

// The robot as its low-level side reports it: fixed once the driver is open.
struct RobotLayout {
  std::vector<std::string> joint_names;  // the joint order of every array
  std::vector<std::string> ft_frames;    // one per 6-axis F/T sensor
  std::string imu_frame;                 // the IMU's frame (a link of the model)
  double period_s = 0.001;               // one sensor frame and one target per period
};

// One period's raw sensors, as the hardware measures them (no base pose).
struct SensorFrame {
  int64_t robot_time_us = 0;  // the robot's clock when it sampled
  int64_t seq = 0;            // the robot's frame counter, +1 per period
  std::vector<double> q;      // joint encoders, rad (n)
  std::vector<double> qd;     // joint velocities, rad/s (n)
  std::vector<double> tau;    // joint torque sensors, N m (n)
  // F/T sensors (ft_frames.size() x 6): force x y z (N), torque x y z (N m).
  std::vector<double> ft;
  double imu_orientation[4] = {1, 0, 0, 0};  // w x y z, IMU frame to world
  double imu_angular_velocity[3] = {0, 0, 0};  // rad/s, IMU frame
  // Specific force (acceleration minus gravity, as an accelerometer reads
  // it: +9.81 up when still), m/s^2, IMU frame.
  double imu_linear_acceleration[3] = {0, 0, 0};

  // Sizes every array for the layout. Allocates; call once.
  void Resize(const RobotLayout& layout);
};

// One period's joint-servo targets: per joint i the robot applies
//   tau_i = clamp(tau_ff_i + kp_i (q_ref_i - q_i) + kd_i (qd_ref_i - qd_i),
//                 -tau_limit_i, tau_limit_i)
// at its servo rate until the next target. Damping is kp = 0.
struct JointTargets {
  std::vector<double> q_ref, qd_ref, tau_ff, kp, kd, tau_limit;  // (n) each

  void Resize(int n);  // every array to n zeros. Allocates; call once.
};

// The link's health as the driver sees it, since it opened.
struct LinkStats {
  int64_t frames_received = 0;  // sensor frames accepted
  int64_t frames_lost = 0;      // gaps in the robot's seq
  int64_t frames_rejected = 0;  // corrupt, wrong version or layout, stale
  int64_t targets_sent = 0;
  double latency_ms = 0.0;      // last round trip target -> sensors, or 0 if unknown
  double max_latency_ms = 0.0;
};

class RobotDriver {
 public:
  virtual ~RobotDriver() = default;

  // The robot's layout; valid for the driver's lifetime.
  virtual const RobotLayout& layout() const = 0;

  // Waits at most `timeout` for the next sensor frame. Returns true with
  // *frame (sized by SensorFrame::Resize) holding the newest frame that
  // arrived, false when none came in time. Frames older than the last one
  // returned are dropped (queue depth 1). No allocation.
  virtual bool Read(SensorFrame* frame, std::chrono::nanoseconds timeout) = 0;

  // Sends the targets of this period (sized for the layout). No allocation.
  virtual void Write(const JointTargets& targets) = 0;

  virtual LinkStats link_stats() const = 0;
};

}  // namespace wbc::bridge
