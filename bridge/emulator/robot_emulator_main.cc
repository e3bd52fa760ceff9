// wbc-robot-emulator: the robot's end of the wbc robot link (bridge/PROTOCOL.md),
// COMAN in MuJoCo paced in real time, for wbc-hwbridge's udp driver. The
// servo, sensor, watchdog and link models live in wbc_robot_emulator; this
// is the loop, the socket and the files.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bridge/emulator/emulator_options.h"
#include "bridge/emulator/robot_link.h"
#include "bridge/emulator/sensor_model.h"
#include "bridge/emulator/servo_reference.h"
#include "bridge/udp_socket.h"
#include "model/program_main.h"
#include "model/robot_description.h"
#include "sim/joint_servo.h"
#include "sim/sim_scene.h"
#include "sim/state_builder.h"

namespace {

namespace emulator = wbc::bridge::emulator;
using Clock = std::chrono::steady_clock;
constexpr const char* kProgram = "wbc-robot-emulator";


// Everything read from the command line's files and addresses before the
// robot starts: a failure here is bad input (exit status 2).
struct Setup {
  std::unique_ptr<wbc::sim::SimScene> scene;
  wbc::bridge::RobotLayout layout;
  std::unique_ptr<emulator::SensorModel> sensors;  // on *scene
  wbc::bridge::UdpAddress listen, bridge;
};

Setup Load(const emulator::EmulatorOptions& options) {
  Setup setup;
  setup.listen = wbc::bridge::ParseUdpAddress(options.listen);
  setup.bridge = wbc::bridge::ParseUdpAddress(options.bridge);
  for (const auto& joint : wbc::model::LoadRobotDescription(options.urdf_path).joints)
    setup.layout.joint_names.push_back(joint.name);
  setup.scene = std::make_unique<wbc::sim::SimScene>(options.mjcf_path, setup.layout.joint_names);
  for (const auto& sensor : setup.scene->force_torque_sensors())
    setup.layout.ft_frames.push_back(sensor.frame);
  setup.layout.imu_frame = options.imu_frame;
  setup.layout.period_s = setup.scene->timestep_s();
  setup.sensors = std::make_unique<emulator::SensorModel>(*setup.scene, options.imu_frame,
                                                          options.noise, options.seed);
  return setup;
}

// The hidden ground truth, one CSV row per period (for tests of an estimator).
class TruthWriter {
 public:
  explicit TruthWriter(const std::string& path) {
    if (path.empty()) return;
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) throw std::runtime_error("cannot write --truth " + path);
    std::setvbuf(file_, nullptr, _IOLBF, 0);  // whole rows, readable while the robot runs
    std::fprintf(file_, "time_us,x,y,z,qw,qx,qy,qz,vx,vy,vz\n");
  }
  ~TruthWriter() {
    if (file_ != nullptr) std::fclose(file_);
  }
  TruthWriter(const TruthWriter&) = delete;
  TruthWriter& operator=(const TruthWriter&) = delete;
  void Write(const wbc::robot_state_t& s) {
    if (file_ == nullptr) return;
    std::fprintf(file_, "%lld,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                 static_cast<long long>(s.utime), s.base_position[0], s.base_position[1],
                 s.base_position[2], s.base_orientation[0], s.base_orientation[1],
                 s.base_orientation[2], s.base_orientation[3], s.base_linear_velocity[0],
                 s.base_linear_velocity[1], s.base_linear_velocity[2]);
  }

 private:
  std::FILE* file_ = nullptr;
};

int Run(const emulator::EmulatorOptions& options, Setup& setup) {
  wbc::sim::SimScene& scene = *setup.scene;
  const int n = scene.num_joints();
  std::vector<double> effort(n);
  for (int i = 0; i < n; ++i) effort[i] = std::max(-scene.tau_min()[i], scene.tau_max()[i]);
  wbc::sim::JointServo servo(&scene, options.servo_substeps);
  emulator::ServoReference reference(scene.home_q(), effort,
                                     std::llround(options.target_timeout_ms * 1000.0));
  // Power-on: the robot stands under its home hold before the link opens,
  // as a real robot stands, held by its firmware, when a bridge connects.
  const int64_t stand_periods = std::llround(options.stand_s / servo.period_s());
  for (int64_t k = 0; k < stand_periods && !wbc::model::StopRequested(); ++k) servo.Advance(reference.reference());
  emulator::RobotLink link(setup.layout, setup.listen, setup.bridge, options.link,
                           options.seed + 1);
  TruthWriter truth_file(options.truth_path);

  wbc::robot_state_t truth{};
  wbc::sim::InitRobotState(scene, &truth);
  wbc::bridge::SensorFrame frame;
  frame.Resize(setup.layout);
  wbc::bridge::JointTargets targets;
  targets.Resize(n);
  wbc::bridge::PacketInfo received, echo;  // the last targets taken, the last applied

  const double dt = servo.period_s();
  const int64_t period_us = std::llround(dt * 1e6);
  const int64_t max_periods =
      options.duration_s > 0.0 ? std::max<int64_t>(1, std::llround(options.duration_s / dt)) : -1;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
  int64_t periods = 0, accepted = 0, refused = 0;
  auto next_tick = Clock::now();
  while (!wbc::model::StopRequested() && (max_periods < 0 || periods < max_periods)) {
    const int64_t now_us = scene.time_us();
    if (link.TakeTargets(&targets, &received)) {
      if (reference.Accept(targets, now_us)) {
        ++accepted;
        echo = received;
      } else if (refused++ == 0) {
        std::fprintf(stderr, "%s: targets refused: a negative gain or a tau_limit <= 0 "
                     "(further ones counted in the summary)\n", kProgram);
      }
    }
    for (uint32_t bits = link.TakeNewRejects(), r = 0; bits != 0; bits >>= 1, ++r)
      if (bits & 1u)
        std::fprintf(stderr, "%s: a datagram on %s refused: %s (further ones counted in the "
                     "summary)\n", kProgram, options.listen.c_str(),
                     wbc::bridge::DecodeResultText(static_cast<wbc::bridge::DecodeResult>(r)));
    if (reference.Update(now_us, period_us) && reference.watchdog_holds() == 1)
      std::fprintf(stderr, "%s: no valid targets for %g ms at t = %.3f s: holding the last "
                   "q_ref (qd_ref 0, tau_ff 0) until targets come (further holds counted in "
                   "the summary)\n", kProgram, options.target_timeout_ms,
                   static_cast<double>(now_us) * 1e-6);

    servo.Advance(reference.reference());
    ++periods;
    wbc::sim::FillRobotState(scene, periods, &truth);
    setup.sensors->Measure(truth, &frame);
    link.SendSensors(frame, wbc::bridge::PacketInfo{static_cast<uint32_t>(periods), truth.utime,
                                                    echo.seq, echo.time_us});
    truth_file.Write(truth);

    next_tick += period;
    const auto now = Clock::now();
    if (now - next_tick > std::chrono::milliseconds(100)) next_tick = now;  // fell behind
    link.ServeUntil(next_tick);
  }

  std::printf("%s: robot_time=%.3f s periods=%lld targets=%lld refused=%lld rejected=%lld%s%s "
              "stale=%lld superseded=%lld targets_lost=%lld sensors_sent=%lld sensors_lost=%lld "
              "watchdog_holds=%lld\n",
              kProgram, static_cast<double>(scene.time_us()) * 1e-6,
              static_cast<long long>(periods), static_cast<long long>(accepted),
              static_cast<long long>(refused), static_cast<long long>(link.rejects().total()),
              link.rejects().total() > 0 ? " " : "", link.rejects().Text().c_str(),
              static_cast<long long>(link.stale_targets()),
              static_cast<long long>(link.superseded_targets()),
              static_cast<long long>(link.targets_dropped()),
              static_cast<long long>(link.sensors_sent()),
              static_cast<long long>(link.sensors_dropped()),
              static_cast<long long>(reference.watchdog_holds()));
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return wbc::model::ProgramMain<emulator::EmulatorOptions, Setup>(
      kProgram, argc, argv, emulator::ParseEmulatorOptions, emulator::EmulatorUsage, Load, Run);
}
