#pragma once
// The joint-level PD + feed-forward law that wbc-sim applies at every physics
// step (and wbc-robot-emulator at every servo step). Pure: no MuJoCo, no LCM.

#include "supervisor/joint_reference.h"

namespace wbc::sim {

// Saturated PD + feed-forward torque, per joint i in [0, n):
//   tau_i = clamp(tau_ff_i + kp_i (q_ref_i - q_i) + kd_i (qd_ref_i - qd_i),
//                 max(tau_min_i, -tau_limit_i), min(tau_max_i, tau_limit_i))
// q, qd, tau_min, tau_max, tau: (n x 1) with n = ref.size().
// Preconditions: tau_min_i <= tau_max_i; every pointer holds n doubles.
// A non-finite unsaturated torque (it cannot come from a checked command)
// becomes 0 rather than propagating into the physics.
// No allocation; throws nothing.
void ComputePdTorque(const supervisor::JointReference& ref, const double* q,
                     const double* qd, const double* tau_min,
                     const double* tau_max, double* tau) noexcept;

}  // namespace wbc::sim
