// The daemon's tick allocates nothing in steady state: decoding the state
// message, the controller tick, encoding the command and the status.

#include "daemon/controller.h"

#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "lcmtypes/lcm_codec.h"
#include "sim/command_supervisor.h"
#include "sim/joint_servo.h"
#include "sim/sim_scene.h"
#include "sim/state_builder.h"
#include "tests/support/coman.h"
#include "tests/support/malloc_counter.h"

namespace wbc::daemon {
namespace {

// The daemon's loop against the sim, in process: state encoded and decoded,
// the tick, command and status encoded, the command decoded and applied.
struct Loop {
  Loop()
      : robot_owner(test::LoadComan(false)),
        stack(controllers::LoadStack(test::SourcePath("controllers/config/coman_squat.yaml"),
                                     *robot_owner)),
        scene(test::SourcePath("mjcf/coman_scene.xml"), robot_owner->joint_names()),
        servo(&scene, sim::kDefaultServoSubsteps),
        controller(std::move(robot_owner), std::move(stack)) {
    scene.ResetToHome();
    sim::InitRobotState(scene, &sent);
    state.Resize(controller.robot());
    reference.Resize(scene.num_joints());
  }

  void Step() {
    sim::FillRobotState(scene, k++, &sent);
    const int size = lcmtypes::EncodeMessage(sent, &state_buffer);
    REQUIRE(lcmtypes::DecodeMessage(state_buffer.data(), size, &received) == lcmtypes::DecodeStatus::kOk);
    REQUIRE(DecodeState(received, controller.robot(), state).empty());
    controller.Tick(state, command, status);
    REQUIRE(lcmtypes::EncodeMessage(command, &command_buffer) > 0);
    REQUIRE(lcmtypes::EncodeMessage(status, &status_buffer) > 0);
    const int command_size = static_cast<int>(command.getEncodedSize());
    REQUIRE(lcmtypes::DecodeMessage(command_buffer.data(), command_size, &command_received) ==
            lcmtypes::DecodeStatus::kOk);
    sim::CopyCommandToReference(command, &reference);
    servo.Advance(reference);
  }
  void Steps(int count) {
    for (int i = 0; i < count; ++i) Step();
  }

  // Both wrists to dz_m below where they are now, in 0.5 s.
  void MoveWrists(double dz_m) {
    const model::RobotModel& robot = controller.robot();
    for (const char* side : {"left", "right"}) {
      wbc::task_reference_t ref{};
      ref.task = std::string(side) + "_wrist";
      ref.kind = wbc::task_reference_t::KIND_TRAJECTORY;
      const Eigen::Isometry3d X =
          robot.FramePose(robot.FrameIndex(side[0] == 'l' ? "l_wrist" : "r_wrist"));
      for (int i = 0; i < 3; ++i) ref.position[i] = X.translation()(i);
      ref.position[2] -= dz_m;
      ref.orientation[0] = 1.0;
      ref.duration_s = 0.5;
      REQUIRE(controller.ApplyReference(ref, static_cast<double>(scene.time_us()) * 1e-6).empty());
    }
  }

  std::unique_ptr<model::RobotModel> robot_owner;
  controllers::LoadedStack stack;
  sim::SimScene scene;
  sim::JointServo servo;
  Controller controller;
  int k = 0;
  wbc::robot_state_t sent{}, received{};
  MeasuredState state;
  wbc::joint_command_t command{}, command_received{};
  wbc::controller_status_t status{};
  std::vector<uint8_t> state_buffer, command_buffer, status_buffer;
  sim::JointReference reference;
};

TEST_CASE("1000 steady-state ticks, LCM encode and decode included, allocate nothing",
          "[daemon]") {
  Loop loop;
  loop.Steps(200);  // sizes every buffer, settles
  const long allocations = test::CountAllocations([&] { loop.Steps(1000); });
  CHECK(loop.command.mode == wbc::joint_command_t::MODE_TRACK);
  CHECK(allocations == 0);
}

TEST_CASE("1000 ticks of the hands moving down and up allocate nothing", "[daemon]") {
  // The squat's motion: the torque and velocity limits become active and
  // inactive, the levels switch between the unconstrained minimum and the
  // back-end, warm starts grow and shrink. References are applied between
  // the counted stretches (a reference is not a tick).
  Loop loop;
  loop.Steps(200);
  loop.MoveWrists(0.10);
  const long down = test::CountAllocations([&] { loop.Steps(500); });
  loop.MoveWrists(-0.10);
  const long up = test::CountAllocations([&] { loop.Steps(500); });
  CHECK(loop.command.mode == wbc::joint_command_t::MODE_TRACK);
  CHECK(loop.status.fault.empty());
  CHECK(down == 0);
  CHECK(up == 0);
}

}  // namespace
}  // namespace wbc::daemon
