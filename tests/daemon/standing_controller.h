#pragma once
// Test support: a Controller on the shipped squat stack and a measured
// state of COMAN standing at home, each ankle carrying half its weight.

#include <memory>
#include <string>

#include "controllers/config/stack_loader.h"
#include "daemon/controller.h"
#include "tests/support/coman.h"

namespace wbc::daemon {

// The squat stack ticked on one measured state that never moves: the
// reference integrates away from it, the servo's predicted error grows, and
// torque rows bind. The trajectory governor would then slow the
// trajectories these tests follow tick by tick; it is off unless a test
// switches it on. `overlay`: stack-file keys laid over the squat stack's
// (e.g. "references: {max_target_step_m: 0.1}").
struct StandingController {
  explicit StandingController(bool governor = false, const std::string& overlay = "") {
    auto robot = test::LoadComan(false);
    auto stack = controllers::LoadStackFromString(
        "extends: coman_squat.yaml\n" + overlay, test::SourcePath("controllers/config/overlay.yaml"), *robot);
    stack.governor.enabled = governor;
    controller = std::make_unique<Controller>(std::move(robot), std::move(stack));
    const model::RobotModel& r = controller->robot();
    state.Resize(r);
    state.q = test::LoadComan(true)->Keyframe("home");
    state.v.setZero();
    state.tau.setZero();
    // Each ankle carries half the weight: +z in the sensor frame.
    for (const char* frame : {"l_leg_ft", "r_leg_ft"}) {
      MeasuredWrench w;
      w.frame = frame;
      w.force_S.z() = 0.5 * r.total_mass() * 9.81;
      state.wrenches.push_back(w);
    }
  }
  std::unique_ptr<Controller> controller;
  MeasuredState state;
  wbc::joint_command_t command;
  wbc::controller_status_t status;
};

}  // namespace wbc::daemon
