#include "bridge/robot_driver.h"

namespace wbc::bridge {

void SensorFrame::Resize(const RobotLayout& layout) {
  const std::size_t n = layout.joint_names.size();
  q.assign(n, 0.0);
  qd.assign(n, 0.0);
  tau.assign(n, 0.0);
  ft.assign(6 * layout.ft_frames.size(), 0.0);
}

void JointTargets::Resize(int n) {
  const auto size = static_cast<std::size_t>(n);
  for (auto* array : {&q_ref, &qd_ref, &tau_ff, &kp, &kd, &tau_limit}) array->assign(size, 0.0);
}

}  // namespace wbc::bridge
