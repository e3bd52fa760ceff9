#pragma once
// The joint servos wbc-sim runs between two bus messages. A robot's joint
// controllers run faster than its whole-body loop; here the saturated PD law
// (pd_law.h) is recomputed at every physics substep, `substeps` of them per
// control period (the MJCF timestep, 1 ms for COMAN), against the reference
// of the last command. State goes out and commands come in once per period.
//
// Why: an explicit PD at 1 ms holds COMAN only with soft leg gains (at
// kp 2000 / kd 40 it chatters at the actuator limits even standing, and at
// the squat's 2000 / 20 the constrained squat collapses), while softer
// servos lag and overshoot the torques the IK predicts. At 2 substeps
// (2 kHz) both hold. Prepare lets the first substep's state-only half
// (about half of a physics step) run while the controller computes its
// command, so in lockstep it is off the critical path.

#include <vector>

#include "sim/pd_law.h"
#include "sim/sim_scene.h"

namespace wbc::sim {

// wbc-sim's default (--servo-substeps): a 2 kHz servo at COMAN's 1 ms period.
inline constexpr int kDefaultServoSubsteps = 2;

class JointServo {
 public:
  // Takes the scene's current timestep as the control period and sets the
  // physics timestep to period / substeps. Throws std::invalid_argument for
  // substeps < 1. The scene must outlive the servo.
  JointServo(SimScene* scene, int substeps);

  // Advances the scene by one control period: per substep, reads q and qd,
  // applies ComputePdTorque(ref) and steps the physics. ref.size() must be
  // the scene's num_joints(). No allocation.
  void Advance(const supervisor::JointReference& ref) noexcept;
  // Optional, before Advance: the part of the first substep that does not
  // depend on the reference (SimScene::PrepareStep), so that it can run
  // while the command is still being computed (wbc-sim does it while it
  // waits for wbcd). Advance then finishes that substep; the result is the
  // same as without Prepare. A second Prepare before Advance does nothing.
  void Prepare() noexcept;

  double period_s() const { return period_s_; }
  int substeps() const { return substeps_; }

 private:
  SimScene* scene_;
  int substeps_;
  double period_s_;
  std::vector<double> q_, qd_, tau_;  // (num_joints) scratch
  bool prepared_ = false;             // the first substep's PrepareStep ran
};

}  // namespace wbc::sim
