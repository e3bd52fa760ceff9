// The per-step work of wbc-sim (watchdog update, PD law, torque write-out,
// physics step, state building and encoding) allocates nothing once set up.
// Counts heap allocations (tests/support/malloc_counter.h: every malloc, so
// operator new too) in a window around the steps.

#include <catch2/catch.hpp>

#include <vector>

#include "lcmtypes/lcm_codec.h"
#include "supervisor/command_inbox.h"
#include "supervisor/command_supervisor.h"
#include "sim/pd_law.h"
#include "sim/sim_scene.h"
#include "sim/state_builder.h"
#include "tests/support/bus_fixtures.h"
#include "tests/support/malloc_counter.h"

namespace wbc::sim {
namespace {

TEST_CASE("A sim step allocates nothing after set-up", "[sim][allocation]") {
  const auto names = test::UrdfJointNames();
  SimScene scene(test::ScenePath(), names);
  const int n = scene.num_joints();
  supervisor::SupervisorConfig config;
  config.home_q = scene.home_q();
  config.default_kp.assign(n, 300.0);
  config.default_kd.assign(n, 5.0);
  supervisor::CommandSupervisor supervisor(config);
  supervisor::CommandInbox inbox(scene.joint_names(), &supervisor, 50);
  wbc::robot_state_t state{};
  InitRobotState(scene, &state);
  std::vector<uint8_t> state_bytes, command_bytes;
  std::vector<double> q(n), qd(n), tau(n);
  auto cmd = test::MakeCommand(names, 0.0, 300.0, 5.0);
  cmd.q_ref = scene.home_q();
  REQUIRE(wbc::lcmtypes::EncodeMessage(cmd, &command_bytes) > 0);

  const auto step = [&](int64_t k, bool with_command) {
    scene.ReadJointState(q.data(), qd.data());
    inbox.SetNow(scene.time_us(), q.data());
    FillRobotState(scene, k, &state);
    inbox.SetLastPublished(state.seq);
    REQUIRE(wbc::lcmtypes::EncodeMessage(state, &state_bytes) > 0);
    if (with_command)
      inbox.HandlePayload(command_bytes.data(), static_cast<int>(command_bytes.size()));
    const auto& ref = supervisor.Update(scene.time_us(), q.data());
    ComputePdTorque(ref, q.data(), qd.data(), scene.tau_min().data(),
                    scene.tau_max().data(), tau.data());
    scene.SetJointTorque(tau.data());
    scene.Step();
  };
  for (int64_t k = 0; k < 5; ++k) step(k, true);  // warm-up: buffers reach size

  // Commands, then none, then a fall: track, expiry -> hold, fallen -> damp,
  // all inside the window.
  const long allocations = wbc::test::CountAllocations([&] {
    for (int64_t k = 5; k < 100; ++k) step(k, k < 20);
    CHECK(supervisor.mode() == supervisor::SupervisorMode::kExpiredHold);
    supervisor.SetFallen(q.data());
    for (int64_t k = 100; k < 110; ++k) step(k, false);
  });
  CHECK(supervisor.mode() == supervisor::SupervisorMode::kFallenDamp);
  CHECK(allocations == 0);
}

}  // namespace
}  // namespace wbc::sim
