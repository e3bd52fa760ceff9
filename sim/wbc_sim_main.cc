// wbc-sim: the MuJoCo simulation process of the wbc LCM protocol
// (docs/architecture.md, Channels). All LCM traffic is pumped here, in the main
// loop; the physics, PD law, state building and watchdog live in wbc_sim.

#include <poll.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "lcmtypes/lcm_url.h"
#include "model/robot_description.h"
#include "sim/command_inbox.h"
#include "sim/command_supervisor.h"
#include "sim/fall_detector.h"
#include "sim/joint_servo.h"
#include "sim/pd_law.h"
#include "sim/sim_options.h"
#include "sim/sim_scene.h"
#include "sim/state_ack_inbox.h"
#include "sim/state_builder.h"

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

// LCM handler of <prefix>COMMAND: the inbox does the work; problems not
// seen before go to stderr, once each.
struct CommandHandler {
  wbc::sim::CommandInbox* inbox;
  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    const auto result = inbox->HandlePayload(rbuf->data, static_cast<int>(rbuf->data_size));
    if (result.new_problem != nullptr)
      std::fprintf(stderr, "wbc-sim: %s: command rejected: %s\n", channel.c_str(),
                   result.new_problem->c_str());
  }
};

// LCM handler of <prefix>STATE_ACK (--lockstep-ack); a malformed payload
// goes to stderr once.
struct AckHandler {
  wbc::sim::StateAckInbox* inbox;
  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    if (!inbox->HandlePayload(rbuf->data, static_cast<int>(rbuf->data_size)) &&
        inbox->malformed() == 1)
      std::fprintf(stderr, "wbc-sim: %s: payload is not a wbc.state_ack_t; ignored\n",
                   channel.c_str());
  }
};

// Handles every LCM message that arrives before `deadline` (or only those
// already queued when deadline <= now), returning early when `done()`.
template <class Done>
void PumpUntil(lcm::LCM& lcm, Clock::time_point deadline, Done done) {
  pollfd fd{lcm.getFileno(), POLLIN, 0};
  while (!g_stop && !done()) {
    const auto left = deadline - Clock::now();
    const int64_t left_ns =
        std::max<int64_t>(0, std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
    timespec timeout{static_cast<time_t>(left_ns / 1000000000),
                     static_cast<long>(left_ns % 1000000000)};
    const int ready = ppoll(&fd, 1, &timeout, nullptr);
    if (ready > 0 && (fd.revents & POLLIN)) {
      if (lcm.handle() != 0) return;
    } else if (ready == 0 || left_ns == 0) {
      return;  // deadline reached and nothing more queued
    }  // ready < 0: EINTR (a signal); the loop condition sees g_stop
  }
}

std::vector<double> DefaultGains(const wbc::sim::SimScene& scene, double large, double small) {
  std::vector<double> gains(scene.num_joints());
  for (int i = 0; i < scene.num_joints(); ++i)
    gains[i] = std::max(-scene.tau_min()[i], scene.tau_max()[i]) > 10.0 ? large : small;
  return gains;
}

// The scene of --mjcf with the joints of --urdf, in the URDF's order.
std::unique_ptr<wbc::sim::SimScene> LoadScene(const wbc::sim::SimOptions& options) {
  const wbc::model::RobotDescription robot =
      wbc::model::LoadRobotDescription(options.urdf_path);
  std::vector<std::string> joint_names;
  for (const auto& joint : robot.joints) joint_names.push_back(joint.name);
  return std::make_unique<wbc::sim::SimScene>(options.mjcf_path, joint_names);
}

int Run(const wbc::sim::SimOptions& options, wbc::sim::SimScene& scene) {
  const int n = scene.num_joints();

  wbc::sim::SupervisorConfig config;
  config.expiry_us = std::llround(options.command_expiry_ms * 1000.0);
  config.home_q = scene.home_q();
  config.default_kp = DefaultGains(scene, options.hold_kp_large, options.hold_kp_small);
  config.default_kd = DefaultGains(scene, options.hold_kd_large, options.hold_kd_small);
  wbc::sim::CommandSupervisor supervisor(config);
  wbc::sim::FallDetector fall(options.fall);

  lcm::LCM lcm(wbc::lcmtypes::WithReceiveBuffer(options.lcm_url));
  if (!lcm.good()) {
    std::fprintf(stderr, "wbc-sim: cannot open LCM at '%s'; check --lcm-url and the "
                 "multicast route (ip route add 239.0.0.0/8 dev lo)\n",
                 options.lcm_url.c_str());
    return 1;
  }
  const std::string state_channel = options.channel_prefix + "STATE";
  const std::string command_channel = options.channel_prefix + "COMMAND";
  wbc::sim::CommandInbox inbox(scene.joint_names(), &supervisor);
  CommandHandler handler{&inbox};
  lcm.subscribe(command_channel, &CommandHandler::OnMessage, &handler);
  wbc::sim::StateAckInbox acks;
  AckHandler ack_handler{&acks};
  if (options.lockstep_ack)
    lcm.subscribe(options.channel_prefix + "STATE_ACK", &AckHandler::OnMessage, &ack_handler);

  wbc::robot_state_t state;
  wbc::sim::InitRobotState(scene, &state);
  std::vector<uint8_t> buffer;
  std::vector<double> q(n), qd(n);
  wbc::sim::JointServo servo(&scene, options.servo_substeps);

  const double dt = servo.period_s();
  const int64_t max_steps =
      options.duration_s > 0.0 ? std::max<int64_t>(1, std::llround(options.duration_s / dt)) : -1;
  const auto step_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(dt));
  const auto lockstep_timeout = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(options.lockstep_timeout_ms));

  int64_t steps = 0;
  int64_t lockstep_timeouts = 0, ack_timeouts = 0;
  const auto wall_start = Clock::now();
  auto next_tick = wall_start;
  while (!g_stop && (max_steps < 0 || steps < max_steps)) {
    const int64_t now_us = scene.time_us();
    scene.ReadJointState(q.data(), qd.data());
    inbox.SetNow(now_us, q.data());

    wbc::sim::FillRobotState(scene, steps, &state);
    if (!fall.fallen() && fall.Update(state.base_position, state.base_orientation)) {
      supervisor.SetFallen(q.data());
      std::fprintf(stderr,
                   "wbc-sim: the robot fell at t = %.3f s (base at %.3f m, started at %.3f m): "
                   "damping, commands ignored from now on\n",
                   static_cast<double>(now_us) * 1e-6, state.base_position[2], fall.start_height_m());
    }
    if (wbc::lcmtypes::EncodeMessage(state, &buffer) > 0)
      lcm.publish(state_channel, buffer.data(), static_cast<unsigned>(buffer.size()));
    // The state-only half of the next physics step runs while wbcd computes
    // the command (in lockstep, the sim's share of the critical path shrinks).
    servo.Prepare();

    switch (options.mode) {
      case wbc::sim::StepMode::kFast:
        PumpUntil(lcm, Clock::now(), [] { return false; });
        break;
      case wbc::sim::StepMode::kRealtime: {
        next_tick += step_period;
        const auto now = Clock::now();
        if (now - next_tick > std::chrono::milliseconds(100)) next_tick = now;  // fell behind
        PumpUntil(lcm, next_tick, [] { return false; });
        break;
      }
      case wbc::sim::StepMode::kLockstep: {
        inbox.ExpectAnswerTo(state.seq);
        acks.Expect(state.seq);
        const auto acked = [&] { return !options.lockstep_ack || acks.acked(); };
        PumpUntil(lcm, Clock::now() + lockstep_timeout,
                  [&] { return inbox.answered() && acked(); });
        if (!g_stop) {
          if (!inbox.answered()) ++lockstep_timeouts;
          if (!acked()) ++ack_timeouts;
        }
        break;
      }
    }

    const wbc::sim::JointReference& reference = supervisor.Update(now_us, q.data());
    servo.Advance(reference);
    ++steps;
  }

  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const double sim_s = static_cast<double>(scene.time_us()) * 1e-6;
  std::printf(
      "wbc-sim: sim_time=%.3f s steps=%lld commands=%lld rejected=%lld "
      "expired_periods=%lld fallen=%d lockstep_timeouts=%lld acks=%lld ack_timeouts=%lld "
      "wall=%.3f s real_time_factor=%.2f\n",
      sim_s, static_cast<long long>(steps), static_cast<long long>(inbox.received()),
      static_cast<long long>(inbox.rejected()),
      static_cast<long long>(supervisor.expired_periods()), fall.fallen() ? 1 : 0,
      static_cast<long long>(lockstep_timeouts), static_cast<long long>(acks.received()),
      static_cast<long long>(ack_timeouts), wall_s, wall_s > 0 ? sim_s / wall_s : 0.0);
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  wbc::sim::SimOptions options;
  try {
    options = wbc::sim::ParseSimOptions(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const wbc::sim::UsageError& e) {
    std::fprintf(stderr, "wbc-sim: %s\n\n%s", e.what(), wbc::sim::SimUsage().c_str());
    return 2;
  }
  if (options.help) {
    std::printf("%s", wbc::sim::SimUsage().c_str());
    return 0;
  }
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::unique_ptr<wbc::sim::SimScene> scene;
  try {
    scene = LoadScene(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-sim: %s\n", e.what());
    return 2;
  }
  try {
    return Run(options, *scene);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-sim: %s\n", e.what());
    return 1;
  }
}
