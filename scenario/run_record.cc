#include "scenario/run_record.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace wbc::scenario {

const char* TorqueRowName(int8_t row) {
  switch (row) {
    case kRowOff: return "OFF";
    case kRowFree: return "FREE";
    case kRowLower: return "LOWER";
    case kRowUpper: return "UPPER";
    case kRowStatic: return "STATIC";
    case kRowRelaxed: return "RELAXED";
    default: return "?";
  }
}

Eigen::Vector3d PositionError(const TaskSample& s) {
  return Eigen::Vector3d(s.p_ref[0] - s.p[0], s.p_ref[1] - s.p[1], s.p_ref[2] - s.p[2]);
}

double OrientationError(const TaskSample& s) {
  if (std::isnan(s.quat_ref[0])) return kNaN;
  const Eigen::Quaterniond ref(s.quat_ref[0], s.quat_ref[1], s.quat_ref[2], s.quat_ref[3]);
  const Eigen::Quaterniond meas(s.quat[0], s.quat[1], s.quat[2], s.quat[3]);
  const Eigen::Quaterniond e = ref.normalized() * meas.normalized().conjugate();
  // The angle of a unit quaternion, q and -q alike.
  return 2.0 * std::atan2(e.vec().norm(), std::abs(e.w()));
}

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

double OverLimit(double tau, double limit_min, double limit_max) {
  if (tau >= 0) return limit_max > 0 ? tau / limit_max : kNaN;
  return limit_min < 0 ? tau / limit_min : kNaN;
}

bool Limited(const RunRecord& record, const Sample& s, int joint) {
  const auto j = static_cast<std::size_t>(joint);
  if (!s.has_status || j >= s.tau_limit_min.size() || j >= record.joint_effort.size()) return false;
  const double lo = s.tau_limit_min[j], hi = s.tau_limit_max[j];
  if (std::isnan(lo) || std::isnan(hi) || (lo == 0.0 && hi == 0.0)) return false;
  const double effort = record.joint_effort[j];
  // 1e-9 relative: a limit set to the effort itself is no limit.
  const double tol = 1e-9 * std::max(1.0, effort);
  return std::abs(lo) < effort - tol || std::abs(hi) < effort - tol;
}

}  // namespace wbc::scenario
