// The daemon's tick allocates nothing in steady state: decoding the state
// message, the controller tick, encoding the command and the status.

#include "daemon/controller.h"

#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "lcmtypes/lcm_codec.h"
#include "tests/support/malloc_counter.h"
#include "tests/support/sim_loop.h"

namespace wbc::daemon {
namespace {

// The daemon's loop against the sim (tests/support/sim_loop.h), with the
// LCM round trips of the messages: state encoded and decoded, the tick,
// command and status encoded, the command decoded and applied.
struct Loop {
  void Step() {
    sim.Measure();
    const int size = lcmtypes::EncodeMessage(sim.sent, &state_buffer);
    REQUIRE(lcmtypes::DecodeMessage(state_buffer.data(), size, &received) == lcmtypes::DecodeStatus::kOk);
    REQUIRE(DecodeState(received, sim.controller->robot(), sim.state).empty());
    sim.controller->Tick(sim.state, sim.command, sim.status);
    REQUIRE(lcmtypes::EncodeMessage(sim.command, &command_buffer) > 0);
    REQUIRE(lcmtypes::EncodeMessage(sim.status, &status_buffer) > 0);
    const int command_size = static_cast<int>(sim.command.getEncodedSize());
    REQUIRE(lcmtypes::DecodeMessage(command_buffer.data(), command_size, &command_received) ==
            lcmtypes::DecodeStatus::kOk);
    sim.Actuate();
  }
  void Steps(int count) {
    for (int i = 0; i < count; ++i) Step();
  }

  // Both wrists to dz_m below where they are now, in duration_s.
  void MoveWrists(double dz_m, double duration_s) {
    const model::RobotModel& robot = sim.controller->robot();
    for (const char* side : {"left", "right"}) {
      wbc::task_reference_t ref{};
      ref.task = std::string(side) + "_wrist";
      ref.kind = wbc::task_reference_t::KIND_TRAJECTORY;
      const Eigen::Isometry3d X =
          robot.FramePose(robot.FrameIndex(side[0] == 'l' ? "l_wrist" : "r_wrist"));
      for (int i = 0; i < 3; ++i) ref.position[i] = X.translation()(i);
      ref.position[2] -= dz_m;
      ref.orientation[0] = 1.0;
      ref.duration_s = duration_s;
      REQUIRE(sim.controller->ApplyReference(ref, sim.now_s()).empty());
    }
  }

  test::SimLoop sim{"controllers/config/coman_squat.yaml"};
  wbc::robot_state_t received{};
  wbc::joint_command_t command_received{};
  std::vector<uint8_t> state_buffer, command_buffer, status_buffer;
};

TEST_CASE("1000 steady-state ticks, LCM encode and decode included, allocate nothing",
          "[daemon]") {
  Loop loop;
  loop.Steps(200);  // sizes every buffer, settles
  const long allocations = test::CountAllocations([&] { loop.Steps(1000); });
  CHECK(loop.sim.command.mode == wbc::joint_command_t::MODE_TRACK);
  CHECK(allocations == 0);
}

TEST_CASE("1000 ticks of the hands moving down and up allocate nothing", "[daemon]") {
  // The squat's motion: the torque and velocity limits become active and
  // inactive, the levels switch between the unconstrained minimum and the
  // back-end, warm starts grow and shrink. References are applied between
  // the counted stretches (a reference is not a tick). A tick on which the
  // stack relaxes the torque rows re-sizes its level problems and allocates
  // (stack.h); this motion, slow enough for the legs' 17 N m, has none.
  Loop loop;
  loop.Steps(500);
  loop.MoveWrists(0.10, 1.0);
  int binding = 0, relaxed = 0;
  auto steps = [&](int count) {
    for (int i = 0; i < count; ++i) {
      loop.Step();
      relaxed += loop.sim.status.relaxed ? 1 : 0;
      for (const int8_t row : loop.sim.status.torque_row) {
        binding += row == wbc::controller_status_t::TORQUE_ROW_LOWER ||
                   row == wbc::controller_status_t::TORQUE_ROW_UPPER;
      }
    }
  };
  const long down = test::CountAllocations([&] { steps(500); });
  loop.MoveWrists(-0.10, 1.0);
  const long up = test::CountAllocations([&] { steps(500); });
  CHECK(loop.sim.command.mode == wbc::joint_command_t::MODE_TRACK);
  CHECK(loop.sim.status.fault.empty());
  REQUIRE(relaxed == 0);
  CHECK(binding > 0);  // the torque rows did bind
  CHECK(down == 0);
  CHECK(up == 0);
}

}  // namespace
}  // namespace wbc::daemon
