// The per-step work of wbc-sim (watchdog update, PD law, torque write-out,
// physics step, state building and encoding) allocates nothing once set up.
// Counts global operator new calls in a window around the steps.

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "lcmtypes/lcm_codec.h"
#include "sim/command_inbox.h"
#include "sim/command_supervisor.h"
#include "sim/pd_law.h"
#include "sim/sim_scene.h"
#include "sim/state_builder.h"
#include "tests/sim/sim_test_util.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace wbc::sim {
namespace {

TEST_CASE("A sim step allocates nothing after set-up", "[sim][allocation]") {
  const auto names = test::UrdfJointNames();
  SimScene scene(test::ScenePath(), names);
  const int n = scene.num_joints();
  SupervisorConfig config;
  config.home_q = scene.home_q();
  config.default_kp.assign(n, 300.0);
  config.default_kd.assign(n, 5.0);
  config.damp_after_us = 20000;
  CommandSupervisor supervisor(config);
  CommandInbox inbox(scene.joint_names(), &supervisor);
  wbc::robot_state_t state;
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

  const long before = g_allocations.load();
  // Commands, then none: track, expiry -> hold -> damp, all inside the window.
  for (int64_t k = 5; k < 100; ++k) step(k, k < 20);
  const long allocations = g_allocations.load() - before;
  CHECK(supervisor.mode() == SupervisorMode::kExpiredDamp);
  CHECK(allocations == 0);
}

}  // namespace
}  // namespace wbc::sim
