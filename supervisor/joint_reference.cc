#include "supervisor/joint_reference.h"

#include <limits>

namespace wbc::supervisor {

void JointReference::Resize(int n) {
  const auto size = static_cast<std::size_t>(n);
  q_ref.assign(size, 0.0);
  qd_ref.assign(size, 0.0);
  tau_ff.assign(size, 0.0);
  kp.assign(size, 0.0);
  kd.assign(size, 0.0);
  tau_limit.assign(size, std::numeric_limits<double>::infinity());
}

}  // namespace wbc::supervisor
