// wbc-hwbridge: the robot's side of the wbc LCM protocol for a robot behind
// a driver (bridge/README.md). Per sensor frame: the state (base pose
// estimated) goes out on <prefix>STATE, the command answering it is awaited
// for --command-wait-ms, and the supervisor's reference goes down as the
// joint targets. The supervisor and the bus side are wbc-sim's
// (supervisor/robot_bus.h).

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "bridge/bridge_options.h"
#include "bridge/driver_registry.h"
#include "bridge/robot_driver.h"
#include "bridge/sensor_state.h"
#include "lcmtypes/lcm_codec.h"
#include "lcmtypes/lcm_url.h"
#include "model/program_main.h"
#include "model/robot_model.h"
#include "supervisor/robot_bus.h"
#include "supervisor/supervisor_options.h"
#include "wbc/bridge_status_t.hpp"

namespace {

using Clock = std::chrono::steady_clock;


// The robot as the bridge expects it: the model's joints, the SRDF's F/T
// frames, the IMU frame, the period.
wbc::bridge::RobotLayout Layout(const wbc::model::RobotModel& robot,
                                const wbc::bridge::BridgeOptions& options) {
  wbc::bridge::RobotLayout layout;
  layout.joint_names = robot.joint_names();
  layout.ft_frames = robot.description().force_torque_frames;
  layout.imu_frame = options.imu_frame;
  layout.period_s = options.period_ms * 1e-3;
  return layout;
}

// <prefix>BRIDGE: the link's statistics and the estimator's health.
class BridgeStatus {
 public:
  BridgeStatus(lcm::LCM* lcm, const std::string& channel, const std::string& driver)
      : lcm_(lcm), channel_(channel) {
    msg_.driver = driver;
  }
  void Publish(int64_t now_us, bool link_up, const wbc::bridge::LinkStats& link,
               int64_t link_downs, const wbc::model::BaseEstimator& estimator,
               int64_t frames_without_contact) {
    msg_.utime = now_us;
    msg_.link_up = link_up ? 1 : 0;
    msg_.frames_received = link.frames_received;
    msg_.frames_lost = link.frames_lost;
    msg_.frames_rejected = link.frames_rejected;
    msg_.targets_sent = link.targets_sent;
    msg_.link_downs = link_downs;
    const double seen = static_cast<double>(link.frames_received + link.frames_lost);
    msg_.loss_fraction = seen > 0 ? static_cast<double>(link.frames_lost) / seen : 0.0;
    msg_.latency_ms = link.latency_ms;
    msg_.max_latency_ms = link.max_latency_ms;
    msg_.feet_in_contact = estimator.feet_in_contact();
    msg_.frames_without_contact = frames_without_contact;
    if (wbc::lcmtypes::EncodeMessage(msg_, &buffer_) > 0)
      lcm_->publish(channel_, buffer_.data(), static_cast<unsigned>(buffer_.size()));
  }
  const wbc::bridge_status_t& last() const { return msg_; }

 private:
  lcm::LCM* lcm_;
  std::string channel_;
  wbc::bridge_status_t msg_{};
  std::vector<uint8_t> buffer_;
};

void CopyReference(const wbc::supervisor::JointReference& ref, wbc::bridge::JointTargets* t) {
  t->q_ref = ref.q_ref;  // same sizes: no allocation
  t->qd_ref = ref.qd_ref;
  t->tau_ff = ref.tau_ff;
  t->kp = ref.kp;
  t->kd = ref.kd;
  t->tau_limit = ref.tau_limit;
}

// The robot's model (layout, supervisor) and the estimator's own copy,
// checked against the options' frames and joints (--foot, --imu-frame,
// --torque-limit) before the robot is touched.
struct Models {
  std::unique_ptr<wbc::model::RobotModel> robot, estimator;
};
Models LoadModels(const wbc::bridge::BridgeOptions& options) {
  const auto description = wbc::model::LoadRobotDescription(options.urdf_path, options.srdf_path);
  Models models{std::make_unique<wbc::model::RobotModel>(description, options.mjcf_path),
                std::make_unique<wbc::model::RobotModel>(description, options.mjcf_path)};
  wbc::bridge::SensorState check(*models.estimator, Layout(*models.robot, options),
                                 options.estimator);
  wbc::supervisor::MakeSupervisorConfig(options.supervisor, description,
                                        std::vector<double>(description.joints.size(), 0.0),
                                        options.period_ms * 1e-3);
  return models;
}

int Run(const wbc::bridge::BridgeOptions& options, wbc::model::RobotModel& robot,
        wbc::model::RobotModel& estimator_model) {
  const wbc::bridge::RobotLayout layout = Layout(robot, options);
  wbc::bridge::SensorState sensors(estimator_model, layout, options.estimator);

  wbc::bridge::DriverOptions driver_options;
  driver_options.layout = layout;
  driver_options.local_address = options.listen_address;
  driver_options.robot_address = options.robot_address;
  std::unique_ptr<wbc::bridge::RobotDriver> driver;
  try {
    driver = wbc::bridge::MakeDriver(options.driver, driver_options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-hwbridge: cannot open the %s driver: %s\n", options.driver.c_str(),
                 e.what());
    return 1;
  }

  lcm::LCM lcm(wbc::lcmtypes::WithReceiveBuffer(options.lcm_url));
  if (!lcm.good()) {
    std::fprintf(stderr, "wbc-hwbridge: cannot open LCM at '%s'; check --lcm-url and the "
                 "multicast route (ip route add 239.0.0.0/8 dev lo)\n",
                 options.lcm_url.c_str());
    return 1;
  }
  const auto link_timeout = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(options.link_timeout_ms));
  const auto command_wait = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(options.command_wait_ms));
  const auto wall_start = Clock::now();
  const auto wall_end = wall_start + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(options.duration_s));
  const auto running = [&] {
    return !wbc::model::StopRequested() && (options.duration_s <= 0.0 || Clock::now() < wall_end);
  };
  wbc::bridge::SensorFrame frame;
  frame.Resize(layout);
  std::fprintf(stderr, "wbc-hwbridge: waiting for the robot's first sensor frame (%s driver)\n",
               options.driver.c_str());
  bool have_frame = false;
  while (running() && !(have_frame = driver->Read(&frame, link_timeout))) {
  }
  if (!have_frame) {  // nothing was sent
    std::fprintf(stderr, "wbc-hwbridge: %s before the robot's first sensor frame\n",
                 wbc::model::StopRequested() ? "stopped" : "--duration ran out");
    return wbc::model::StopRequested() ? 0 : 1;
  }
  wbc::supervisor::RobotBusConfig config;
  config.program = "wbc-hwbridge";
  config.channel_prefix = options.channel_prefix;
  config.joint_names = layout.joint_names;
  // Before any command the supervisor holds where the robot is.
  config.supervisor = wbc::supervisor::MakeSupervisorConfig(options.supervisor, robot.description(),
                                                            frame.q, layout.period_s);
  config.fall = options.supervisor.fall;
  config.session = options.session;
  wbc::supervisor::RobotBus bus(&lcm, config);
  BridgeStatus status(&lcm, options.channel_prefix + "BRIDGE", options.driver);

  wbc::bridge::JointTargets targets;
  targets.Resize(static_cast<int>(layout.joint_names.size()));
  wbc::robot_state_t state{};
  sensors.Init(&state);

  constexpr int64_t kStatusPeriodUs = 100000;
  int64_t seq = 0, last_status_us = -kStatusPeriodUs, link_downs = 0, frames_without_contact = 0;
  bool link_up = false, ever_up = false;
  for (bool fresh = true; running(); fresh = false) {
    if (!fresh && !driver->Read(&frame, link_timeout)) {
      if (link_up) {
        ++link_downs;
        std::fprintf(stderr, "wbc-hwbridge: no sensor frame for %.0f ms after t = %.3f s: the "
                     "link is down; the robot's own watchdog holds it\n",
                     options.link_timeout_ms, static_cast<double>(state.utime) * 1e-6);
        status.Publish(state.utime, false, driver->link_stats(), link_downs, sensors.estimator(),
                       frames_without_contact);
      }
      link_up = false;
      continue;
    }
    const auto arrived = Clock::now();
    if (!link_up) {
      std::fprintf(stderr, "wbc-hwbridge: sensor frames %s at robot time %.3f s\n",
                   ever_up ? "again" : "arriving", static_cast<double>(frame.robot_time_us) * 1e-6);
      link_up = ever_up = true;
    }
    sensors.Fill(frame, seq++, &state);
    if (sensors.estimator().feet_in_contact() == 0) ++frames_without_contact;
    bus.BeginPeriod(frame.robot_time_us, state.q.data(), state);
    bus.ExpectAnswerTo(state.seq);
    bus.PumpUntil(arrived + command_wait, [&] { return bus.answered(); }, wbc::model::StopFlag());
    CopyReference(bus.EndPeriod(), &targets);
    driver->Write(targets);
    if (frame.robot_time_us - last_status_us >= kStatusPeriodUs) {
      last_status_us = frame.robot_time_us;
      status.Publish(frame.robot_time_us, true, driver->link_stats(), link_downs,
                     sensors.estimator(), frames_without_contact);
    }
  }

  const wbc::bridge::LinkStats link = driver->link_stats();
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  std::printf(
      "wbc-hwbridge: robot_time=%.3f s states=%lld %s frames=%lld lost=%lld "
      "frames_rejected=%lld targets=%lld link_downs=%lld max_latency=%.3f ms "
      "frames_without_contact=%lld wall=%.3f s\n",
      static_cast<double>(state.utime) * 1e-6, static_cast<long long>(seq),
      bus.SummaryFields().c_str(), static_cast<long long>(link.frames_received),
      static_cast<long long>(link.frames_lost), static_cast<long long>(link.frames_rejected),
      static_cast<long long>(link.targets_sent), static_cast<long long>(link_downs),
      link.max_latency_ms, static_cast<long long>(frames_without_contact), wall_s);
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return wbc::model::ProgramMain<wbc::bridge::BridgeOptions, Models>(
      "wbc-hwbridge", argc, argv, wbc::bridge::ParseBridgeOptions, wbc::bridge::BridgeUsage,
      LoadModels, [](const wbc::bridge::BridgeOptions& options, Models& models) {
        return Run(options, *models.robot, *models.estimator);
      });
}
