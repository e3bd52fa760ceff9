#include "sim/pd_law.h"

#include <algorithm>
#include <cmath>

namespace wbc::sim {

void JointReference::Resize(int n) {
  const auto size = static_cast<std::size_t>(n);
  q_ref.assign(size, 0.0);
  qd_ref.assign(size, 0.0);
  tau_ff.assign(size, 0.0);
  kp.assign(size, 0.0);
  kd.assign(size, 0.0);
}

void ComputePdTorque(const JointReference& ref, const double* q,
                     const double* qd, const double* tau_min,
                     const double* tau_max, double* tau) noexcept {
  const int n = ref.size();
  for (int i = 0; i < n; ++i) {
    double t = ref.tau_ff[i] + ref.kp[i] * (ref.q_ref[i] - q[i]) +
               ref.kd[i] * (ref.qd_ref[i] - qd[i]);
    if (!std::isfinite(t)) t = 0.0;
    tau[i] = std::clamp(t, tau_min[i], tau_max[i]);
  }
}

}  // namespace wbc::sim
