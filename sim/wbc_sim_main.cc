// wbc-sim: the MuJoCo simulation process of the wbc LCM protocol
// (docs/architecture.md, Channels). All LCM traffic is pumped here, in the main
// loop; the physics, PD law, state building and watchdog live in wbc_sim.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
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
#include "model/program_main.h"
#include "model/robot_description.h"
#include "sim/joint_servo.h"
#include "sim/sim_options.h"
#include "sim/sim_scene.h"
#include "sim/state_ack_inbox.h"
#include "sim/state_builder.h"
#include "supervisor/robot_bus.h"
#include "supervisor/supervisor_options.h"

namespace {

using Clock = std::chrono::steady_clock;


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

// The scene of --mjcf with the joints of --urdf, in the URDF's order, and
// the supervisor's configuration for them (a --torque-limit naming no joint
// is bad input, found here).
struct Loaded {
  std::unique_ptr<wbc::sim::SimScene> scene;
  wbc::supervisor::SupervisorConfig supervisor;
};
Loaded LoadScene(const wbc::sim::SimOptions& options) {
  const auto robot = wbc::model::LoadRobotDescription(options.urdf_path);
  std::vector<std::string> joint_names;
  for (const auto& joint : robot.joints) joint_names.push_back(joint.name);
  Loaded out{std::make_unique<wbc::sim::SimScene>(options.mjcf_path, joint_names), {}};
  out.supervisor = wbc::supervisor::MakeSupervisorConfig(options.supervisor, robot,
                                                         out.scene->home_q(),
                                                         out.scene->timestep_s());
  return out;
}

int Run(const wbc::sim::SimOptions& options, wbc::sim::SimScene& scene,
        const wbc::supervisor::SupervisorConfig& supervisor) {
  const int n = scene.num_joints();

  wbc::supervisor::RobotBusConfig config;
  config.program = "wbc-sim";
  config.channel_prefix = options.channel_prefix;
  config.joint_names = scene.joint_names();
  config.supervisor = supervisor;
  config.fall = options.supervisor.fall;
  config.session = options.session;

  lcm::LCM lcm(wbc::lcmtypes::WithReceiveBuffer(options.lcm_url));
  if (!lcm.good()) {
    std::fprintf(stderr, "wbc-sim: cannot open LCM at '%s'; check --lcm-url and the "
                 "multicast route (ip route add 239.0.0.0/8 dev lo)\n",
                 options.lcm_url.c_str());
    return 1;
  }
  wbc::supervisor::RobotBus bus(&lcm, config);
  wbc::sim::StateAckInbox acks(bus.authenticator());
  AckHandler ack_handler{&acks};
  if (options.lockstep_ack)
    lcm.subscribe(options.channel_prefix + "STATE_ACK", &AckHandler::OnMessage, &ack_handler);

  std::vector<double> q(n), qd(n);
  wbc::robot_state_t state{};
  wbc::sim::InitRobotState(scene, &state);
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
  // Lockstep: how long the last answered waits took (a ring), for the wait
  // on a displaced state: the answer to a state displaced by a forgery
  // (RobotBus::displaced) usually never comes (wbcd and the runner took the
  // forgery in its place), so the sim waits for it only as long as an
  // answer takes (4 x the slowest of the last waits, at least 5 ms), not
  // the whole timeout.
  std::array<Clock::duration, 64> answer_waits{};
  std::size_t next_answer_wait = 0;
  constexpr auto kMinDisplacedWait = std::chrono::milliseconds(5);
  const auto wall_start = Clock::now();
  auto next_tick = wall_start;
  const auto never = [] { return false; };
  while (!wbc::model::StopRequested() && (max_steps < 0 || steps < max_steps)) {
    scene.ReadJointState(q.data(), qd.data());
    wbc::sim::FillRobotState(scene, steps, &state);
    bus.BeginPeriod(scene.time_us(), q.data(), state);
    // The state-only half of the next physics step runs while wbcd computes
    // the command (in lockstep, the sim's share of the critical path shrinks).
    servo.Prepare();

    switch (options.mode) {
      case wbc::sim::StepMode::kFast:
        bus.PumpUntil(Clock::now(), never, wbc::model::StopFlag());
        break;
      case wbc::sim::StepMode::kRealtime: {
        next_tick += step_period;
        const auto now = Clock::now();
        if (now - next_tick > std::chrono::milliseconds(100)) next_tick = now;  // fell behind
        bus.PumpUntil(next_tick, never, wbc::model::StopFlag());
        break;
      }
      case wbc::sim::StepMode::kLockstep: {
        bus.ExpectAnswerTo(state.seq);
        acks.Expect(state.seq, state.utime);
        const auto acked = [&] { return !options.lockstep_ack || acks.acked(); };
        const auto done = [&] { return bus.answered() && acked(); };
        const auto start = Clock::now();
        const auto deadline = start + lockstep_timeout;
        bus.PumpUntil(deadline, [&] { return done() || bus.displaced(); }, wbc::model::StopFlag());
        if (!done() && bus.displaced() && !wbc::model::StopRequested()) {
          const auto slowest = *std::max_element(answer_waits.begin(), answer_waits.end());
          const auto wait = std::min<Clock::duration>(
              lockstep_timeout, std::max<Clock::duration>(4 * slowest, kMinDisplacedWait));
          bus.PumpUntil(std::min(deadline, start + wait), done, wbc::model::StopFlag());
        }
        if (done()) {
          answer_waits[next_answer_wait++ % answer_waits.size()] = Clock::now() - start;
          if (bus.displaced()) bus.NoteAnswered();  // the forgery ahead of it was refused
        }
        if (!wbc::model::StopRequested()) {
          if (!bus.answered()) ++lockstep_timeouts;
          if (!acked()) ++ack_timeouts;
        }
        break;
      }
    }
    servo.Advance(bus.EndPeriod());
    ++steps;
  }

  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const double sim_s = static_cast<double>(scene.time_us()) * 1e-6;
  std::printf(
      "wbc-sim: sim_time=%.3f s steps=%lld %s "
      "lockstep_timeouts=%lld acks=%lld ack_timeouts=%lld wall=%.3f s real_time_factor=%.2f\n",
      sim_s, static_cast<long long>(steps), bus.SummaryFields().c_str(),
      static_cast<long long>(lockstep_timeouts), static_cast<long long>(acks.received()),
      static_cast<long long>(ack_timeouts), wall_s, wall_s > 0 ? sim_s / wall_s : 0.0);
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return wbc::model::ProgramMain<wbc::sim::SimOptions, Loaded>(
      "wbc-sim", argc, argv, wbc::sim::ParseSimOptions, wbc::sim::SimUsage, LoadScene,
      [](const wbc::sim::SimOptions& options, Loaded& loaded) {
        return Run(options, *loaded.scene, loaded.supervisor);
      });
}
