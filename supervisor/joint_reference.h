#pragma once
// What a robot's joint servos track, per joint, in the bus joint order (URDF
// order): the output of the command supervisor, the input of the sim's and
// the robot emulator's PD law (sim/pd_law.h), and what the hardware bridge
// sends down to the robot.

#include <vector>

namespace wbc::supervisor {

// Every array has num_joints entries (n x 1).
struct JointReference {
  std::vector<double> q_ref;   // rad
  std::vector<double> qd_ref;  // rad/s
  std::vector<double> tau_ff;  // N m, positive along the joint axis
  std::vector<double> kp;      // N m/rad, >= 0
  std::vector<double> kd;      // N m s/rad, >= 0
  // Symmetric bound on the applied torque, N m, > 0: the servo saturates at
  // [-tau_limit, tau_limit] inside the actuator's own range.
  std::vector<double> tau_limit;

  // Sets every array to n zeros and tau_limit to +infinity (the actuator's
  // range alone). Allocates; call once at set-up.
  void Resize(int n);
  int size() const { return static_cast<int>(q_ref.size()); }
};

}  // namespace wbc::supervisor
