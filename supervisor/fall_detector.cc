#include "supervisor/fall_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wbc::supervisor {

FallDetector::FallDetector(FallLimits limits) : limits_(limits) {
  if (!(limits_.max_tilt_rad > 0.0 && limits_.max_tilt_rad <= M_PI)) {
    throw std::invalid_argument("fall detection: the tilt limit must be in (0, 180] degrees");
  }
  if (!(limits_.min_height_fraction >= 0.0 && limits_.min_height_fraction < 1.0)) {
    throw std::invalid_argument("fall detection: the height fraction must be in [0, 1)");
  }
}

bool FallDetector::Update(const double* p, const double* q) noexcept {
  if (!started_) {
    start_height_m_ = p[2];
    started_ = true;
  }
  const double norm2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  // R(2, 2) of the unit quaternion: the cosine of the base z axis's tilt.
  const double cos_tilt = norm2 > 0.0 ? 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]) / norm2 : -1.0;
  const double tilt = std::acos(std::clamp(cos_tilt, -1.0, 1.0));
  const bool low = p[2] < limits_.min_height_fraction * start_height_m_;
  if (tilt > limits_.max_tilt_rad || low || !std::isfinite(p[2])) fallen_ = true;
  return fallen_;
}

}  // namespace wbc::supervisor
