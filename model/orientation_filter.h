#pragma once
// A complementary filter of the base orientation: the gyro's rate
// integrated every step, pulled towards the IMU's own orientation estimate
// with a time constant. The gyro is smooth over a step and drifts over
// seconds; an IMU's orientation output does not drift but jitters from one
// sample to the next (at 1 kHz, a 0.002 rad jitter moves a foot-anchored
// base estimate by about 1 mm per sample, 1 m/s in its finite difference).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wbc::model {

class OrientationFilter {
 public:
  // time_constant_s >= 0 (0: the measurement as it is). Throws
  // std::invalid_argument otherwise.
  explicit OrientationFilter(double time_constant_s);

  // Starts at R_WB.
  void Reset(const Eigen::Quaterniond& R_WB);
  // One step: w_B, the angular velocity in the base frame (rad/s), over
  // dt_s > 0, and the measured orientation (base to world). Returns the
  // filtered one. No allocation.
  const Eigen::Quaterniond& Update(const Eigen::Vector3d& w_B, const Eigen::Quaterniond& measured,
                                   double dt_s);
  const Eigen::Quaterniond& orientation() const { return R_WB_; }

 private:
  double time_constant_s_;
  bool started_ = false;
  Eigen::Quaterniond R_WB_ = Eigen::Quaterniond::Identity();
};

}  // namespace wbc::model
