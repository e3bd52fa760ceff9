#pragma once
// The joint-level PD + feed-forward law that wbc-sim applies at every physics
// step, and the reference it tracks. Pure: no MuJoCo, no LCM.

#include <vector>

namespace wbc::sim {

// What the PD law tracks, per joint, in the bus joint order (URDF order).
// Every array has num_joints entries (n x 1).
struct JointReference {
  std::vector<double> q_ref;   // rad
  std::vector<double> qd_ref;  // rad/s
  std::vector<double> tau_ff;  // N m, positive along the joint axis
  std::vector<double> kp;      // N m/rad, >= 0
  std::vector<double> kd;      // N m s/rad, >= 0

  // Sets every array to n zeros. Allocates; call once at set-up.
  void Resize(int n);
  int size() const { return static_cast<int>(q_ref.size()); }
};

// Saturated PD + feed-forward torque, per joint i in [0, n):
//   tau_i = clamp(tau_ff_i + kp_i (q_ref_i - q_i) + kd_i (qd_ref_i - qd_i),
//                 tau_min_i, tau_max_i)
// q, qd, tau_min, tau_max, tau: (n x 1) with n = ref.size().
// Preconditions: tau_min_i <= tau_max_i; every pointer holds n doubles.
// A non-finite unsaturated torque (it cannot come from a checked command)
// becomes 0 rather than propagating into the physics.
// No allocation; throws nothing.
void ComputePdTorque(const JointReference& ref, const double* q,
                     const double* qd, const double* tau_min,
                     const double* tau_max, double* tau) noexcept;

}  // namespace wbc::sim
