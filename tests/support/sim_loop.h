#pragma once
// Test support: wbcd's loop against wbc-sim's physics, in process and
// without LCM. Each Step publishes the scene's state as wbc-sim does, decodes
// it, ticks the controller and applies its command through the 2 kHz servo.

#include <memory>
#include <string>

#include "controllers/config/stack_loader.h"
#include "daemon/controller.h"
#include "daemon/measured_state.h"
#include "supervisor/command_supervisor.h"
#include "sim/joint_servo.h"
#include "sim/sim_scene.h"
#include "sim/state_builder.h"
#include "tests/support/coman.h"
#include "wbc/controller_status_t.hpp"
#include "wbc/joint_command_t.hpp"
#include "wbc/robot_state_t.hpp"

namespace wbc::test {

struct SimLoop {
  // The stack file (relative to the source tree) as loaded, then `edit` applied.
  explicit SimLoop(const std::string& stack_file,
                   void (*edit)(controllers::LoadedStack&) = nullptr)
      : scene(SourcePath("mjcf/coman_scene.xml"), LoadComan(false)->joint_names()),
        servo(&scene, sim::kDefaultServoSubsteps) {
    auto robot = LoadComan(false);
    auto stack = controllers::LoadStack(SourcePath(stack_file), *robot);
    if (edit != nullptr) edit(stack);
    controller = std::make_unique<daemon::Controller>(std::move(robot), std::move(stack));
    scene.ResetToHome();
    sim::InitRobotState(scene, &sent);
    state.Resize(controller->robot());
    reference.Resize(scene.num_joints());
  }

  // The state as wbc-sim publishes it, decoded for the controller.
  void Measure() {
    sim::FillRobotState(scene, k++, &sent);
    const std::string error = daemon::DecodeState(sent, controller->robot(), state);
    if (!error.empty()) throw std::runtime_error("SimLoop: " + error);
  }
  // The command through the servo for one control period.
  void Actuate() {
    supervisor::CopyCommandToReference(command, &reference);
    servo.Advance(reference);
  }
  void Step() {
    Measure();
    controller->Tick(state, command, status);
    Actuate();
  }
  void Steps(int count) {
    for (int i = 0; i < count; ++i) Step();
  }
  double now_s() const { return static_cast<double>(scene.time_us()) * 1e-6; }

  sim::SimScene scene;
  sim::JointServo servo;
  std::unique_ptr<daemon::Controller> controller;
  int k = 0;
  wbc::robot_state_t sent{};
  daemon::MeasuredState state;
  wbc::joint_command_t command{};
  wbc::controller_status_t status{};
  supervisor::JointReference reference;
};

}  // namespace wbc::test
