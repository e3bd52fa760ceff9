#include "sim/pd_law.h"

#include <algorithm>
#include <cmath>

namespace wbc::sim {

void ComputePdTorque(const supervisor::JointReference& ref, const double* q,
                     const double* qd, const double* tau_min,
                     const double* tau_max, double* tau) noexcept {
  const int n = ref.size();
  for (int i = 0; i < n; ++i) {
    double t = ref.tau_ff[i] + ref.kp[i] * (ref.q_ref[i] - q[i]) +
               ref.kd[i] * (ref.qd_ref[i] - qd[i]);
    if (!std::isfinite(t)) t = 0.0;
    tau[i] = std::clamp(t, std::max(tau_min[i], -ref.tau_limit[i]),
                        std::min(tau_max[i], ref.tau_limit[i]));
  }
}

}  // namespace wbc::sim
