#include "scenario/settle_speeds.h"

#include <cmath>

namespace wbc::scenario {

void SettleSpeeds::Update(const wbc::robot_state_t& state) {
  const double dt_s = started_ ? 1e-6 * static_cast<double>(state.utime - last_utime_) : 0.0;
  const double a =
      started_ && time_constant_s_ > 0.0 ? std::max(0.0, dt_s) / (time_constant_s_ + dt_s) : 1.0;
  started_ = true;
  last_utime_ = state.utime;
  qd_.resize(state.qd.size(), 0.0);
  max_joint_speed_ = 0.0;
  fastest_joint_ = 0;
  for (std::size_t j = 0; j < qd_.size(); ++j) {
    qd_[j] = a >= 1.0 ? state.qd[j] : qd_[j] + a * (state.qd[j] - qd_[j]);  // exact when raw
    if (std::abs(qd_[j]) > max_joint_speed_) {
      max_joint_speed_ = std::abs(qd_[j]);
      fastest_joint_ = static_cast<int>(j);
    }
  }
  double v2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    v_[k] = a >= 1.0 ? state.base_linear_velocity[k]
                     : v_[k] + a * (state.base_linear_velocity[k] - v_[k]);
    v2 += v_[k] * v_[k];
  }
  base_speed_ = std::sqrt(v2);
}

}  // namespace wbc::scenario
