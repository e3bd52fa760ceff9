#pragma once
// Whether the robot has fallen, from its base pose alone (what a hardware
// bridge has from its base estimator as much as the simulator has it): the
// base tilted more than max_tilt from upright, or lower than
// min_height_fraction of its height at the first update. Latched: a robot
// that fell stays fallen until the process restarts.

namespace wbc::supervisor {

struct FallLimits {
  double max_tilt_rad = 0.785398163397448;  // 45 deg: the base's z axis from the world's, (0, pi]
  double min_height_fraction = 0.6;  // of the base height at the first update, [0, 1)
};

class FallDetector {
 public:
  // Throws std::invalid_argument for limits outside their ranges.
  explicit FallDetector(FallLimits limits);

  // base_position (x, y, z, world), base_orientation (w, x, y, z, base to
  // world). Returns fallen(). No allocation.
  bool Update(const double* base_position, const double* base_orientation) noexcept;
  bool fallen() const { return fallen_; }
  double start_height_m() const { return start_height_m_; }

 private:
  FallLimits limits_;
  bool started_ = false;
  bool fallen_ = false;
  double start_height_m_ = 0.0;
};

}  // namespace wbc::supervisor
