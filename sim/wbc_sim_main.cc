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
#include "supervisor/command_inbox.h"
#include "supervisor/command_supervisor.h"
#include "supervisor/fall_detector.h"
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
  wbc::supervisor::CommandInbox* inbox;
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

// LCM handler of <prefix>ESTOP: STOP damps and latches, RESET releases;
// each one goes to stderr (the reason with it), a malformed payload once.
struct EstopHandler {
  wbc::supervisor::CommandSupervisor* supervisor;
  const std::vector<double>* q;  // the measured joint positions of this step
  const int64_t* now_us;
  int64_t malformed = 0;
  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    wbc::estop_t msg;
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &msg) !=
        wbc::lcmtypes::DecodeStatus::kOk) {
      if (malformed++ == 0)
        std::fprintf(stderr, "wbc-sim: %s: payload is not a wbc.estop_t; ignored\n", channel.c_str());
      return;
    }
    const double t = static_cast<double>(*now_us) * 1e-6;
    const bool latched = supervisor->mode() == wbc::supervisor::SupervisorMode::kEstopDamp;
    if (msg.action == wbc::estop_t::ACTION_STOP) {
      supervisor->SetEstop(q->data());
      if (!latched)  // a repeated STOP changes nothing
        std::fprintf(stderr, "wbc-sim: e-stop at t = %.3f s (%s): damping until a reset\n", t,
                     msg.reason.c_str());
    } else if (msg.action == wbc::estop_t::ACTION_RESET) {
      supervisor->ResetEstop(q->data());
      if (latched)
        std::fprintf(stderr, "wbc-sim: e-stop reset at t = %.3f s (%s): holding the measured "
                     "position until a command\n", t, msg.reason.c_str());
    } else {
      std::fprintf(stderr, "wbc-sim: %s: unknown action %d; ignored\n", channel.c_str(),
                   static_cast<int>(msg.action));
    }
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

// The robot of --urdf and the scene of --mjcf with its joints, in the
// URDF's order.
struct Loaded {
  wbc::model::RobotDescription robot;
  std::unique_ptr<wbc::sim::SimScene> scene;
};
Loaded LoadScene(const wbc::sim::SimOptions& options) {
  Loaded out{wbc::model::LoadRobotDescription(options.urdf_path), nullptr};
  std::vector<std::string> joint_names;
  for (const auto& joint : out.robot.joints) joint_names.push_back(joint.name);
  out.scene = std::make_unique<wbc::sim::SimScene>(options.mjcf_path, joint_names);
  return out;
}

int Run(const wbc::sim::SimOptions& options, const wbc::model::RobotDescription& robot,
        wbc::sim::SimScene& scene) {
  const int n = scene.num_joints();

  wbc::supervisor::SupervisorConfig config;
  config.expiry_us = std::llround(options.command_expiry_ms * 1000.0);
  config.home_q = scene.home_q();
  config.default_kp = DefaultGains(scene, options.hold_kp_large, options.hold_kp_small);
  config.default_kd = DefaultGains(scene, options.hold_kd_large, options.hold_kd_small);
  for (const auto& joint : robot.joints) {
    config.q_min.push_back(joint.limits.lower);
    config.q_max.push_back(joint.limits.upper);
    config.v_max.push_back(joint.limits.velocity);
  }
  config.dt_s = scene.timestep_s();
  wbc::supervisor::CommandSupervisor supervisor(config);
  wbc::supervisor::FallDetector fall(options.fall);

  lcm::LCM lcm(wbc::lcmtypes::WithReceiveBuffer(options.lcm_url));
  if (!lcm.good()) {
    std::fprintf(stderr, "wbc-sim: cannot open LCM at '%s'; check --lcm-url and the "
                 "multicast route (ip route add 239.0.0.0/8 dev lo)\n",
                 options.lcm_url.c_str());
    return 1;
  }
  const std::string state_channel = options.channel_prefix + "STATE";
  const std::string command_channel = options.channel_prefix + "COMMAND";
  // A command answers one of the states of the last command expiry.
  const int64_t max_state_age =
      std::max<int64_t>(0, config.expiry_us / std::max<int64_t>(1, std::llround(scene.timestep_s() * 1e6)));
  wbc::supervisor::CommandInbox inbox(scene.joint_names(), &supervisor, max_state_age);
  CommandHandler handler{&inbox};
  lcm.subscribe(command_channel, &CommandHandler::OnMessage, &handler);
  std::vector<double> q(n), qd(n);
  int64_t now_us = 0;
  EstopHandler estop_handler{&supervisor, &q, &now_us};
  lcm.subscribe(options.channel_prefix + "ESTOP", &EstopHandler::OnMessage, &estop_handler);
  wbc::sim::StateAckInbox acks;
  AckHandler ack_handler{&acks};
  if (options.lockstep_ack)
    lcm.subscribe(options.channel_prefix + "STATE_ACK", &AckHandler::OnMessage, &ack_handler);

  wbc::robot_state_t state;
  wbc::sim::InitRobotState(scene, &state);
  std::vector<uint8_t> buffer;
  wbc::sim::JointServo servo(&scene, options.servo_substeps);

  const double dt = servo.period_s();
  const int64_t max_steps =
      options.duration_s > 0.0 ? std::max<int64_t>(1, std::llround(options.duration_s / dt)) : -1;
  const auto step_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(dt));
  const auto lockstep_timeout = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(options.lockstep_timeout_ms));

  int64_t steps = 0;
  constexpr int64_t kSupervisorStatusPeriodUs = 100000;
  int64_t last_status_us = -kSupervisorStatusPeriodUs;
  const std::string supervisor_channel = options.channel_prefix + "SUPERVISOR";
  std::vector<uint8_t> status_buffer;
  wbc::supervisor::SupervisorMode last_mode = supervisor.mode();
  int64_t lockstep_timeouts = 0, ack_timeouts = 0;
  const auto wall_start = Clock::now();
  auto next_tick = wall_start;
  while (!g_stop && (max_steps < 0 || steps < max_steps)) {
    now_us = scene.time_us();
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
    if (wbc::lcmtypes::EncodeMessage(state, &buffer) > 0) {
      lcm.publish(state_channel, buffer.data(), static_cast<unsigned>(buffer.size()));
      inbox.SetLastPublished(state.seq);
    }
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

    const wbc::supervisor::JointReference& reference = supervisor.Update(now_us, q.data());
    // The supervisor's status every 100 ms and at every change of mode.
    if (supervisor.mode() != last_mode || now_us - last_status_us >= kSupervisorStatusPeriodUs) {
      last_mode = supervisor.mode();
      last_status_us = now_us;
      wbc::supervisor_status_t status{};
      status.utime = now_us;
      status.mode = wbc::supervisor::SupervisorModeCode(supervisor.mode());
      status.commands = inbox.received();
      status.rejected = inbox.rejected();
      status.foreign = inbox.foreign();
      status.ignored = supervisor.ignored_commands();
      status.clamped_commands = supervisor.clamped_commands();
      status.clamped_joints = supervisor.clamped_joints();
      status.expired_periods = supervisor.expired_periods();
      status.estops = supervisor.estops();
      if (wbc::lcmtypes::EncodeMessage(status, &status_buffer) > 0)
        lcm.publish(supervisor_channel, status_buffer.data(), static_cast<unsigned>(status_buffer.size()));
    }
    servo.Advance(reference);
    ++steps;
  }

  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const double sim_s = static_cast<double>(scene.time_us()) * 1e-6;
  std::printf(
      "wbc-sim: sim_time=%.3f s steps=%lld commands=%lld rejected=%lld "
      "foreign=%lld expired_periods=%lld fallen=%d estops=%lld ignored=%lld clamped=%lld "
      "lockstep_timeouts=%lld acks=%lld ack_timeouts=%lld wall=%.3f s real_time_factor=%.2f\n",
      sim_s, static_cast<long long>(steps), static_cast<long long>(inbox.received()),
      static_cast<long long>(inbox.rejected()), static_cast<long long>(inbox.foreign()),
      static_cast<long long>(supervisor.expired_periods()), fall.fallen() ? 1 : 0,
      static_cast<long long>(supervisor.estops()),
      static_cast<long long>(supervisor.ignored_commands()),
      static_cast<long long>(supervisor.clamped_commands()),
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
  Loaded loaded;
  try {
    loaded = LoadScene(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-sim: %s\n", e.what());
    return 2;
  }
  try {
    return Run(options, loaded.robot, *loaded.scene);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-sim: %s\n", e.what());
    return 1;
  }
}
