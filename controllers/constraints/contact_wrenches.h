#pragma once
// The measured force/torque wrenches at a robot's contact sensors, as the
// torque constraint uses them: filtered, rotated to world, and their
// generalised force sum_c J_c^T w_c (contact_generalized_force.h has the sign).
//
// A measurement is the wrench the distal side (foot and floor) applies to
// the robot at the sensor origin, in the sensor's axes (wrench_t.lcm).
//
// Filter (the paper's eq. 9). Printed as "w_t += (w_t - w_{t-1}) 0.9", which
// read literally adds 0.9 times the latest change to the latest sample: a
// lead (extrapolating) filter with gain 1.9 on every step, amplifying noise,
// not a smoother. This implements the evident intent, a first-order low-pass
// (exponential moving average) per sensor, in sensor axes:
//   w_f,t = w_f,t-1 + alpha (w_meas,t - w_f,t-1),  alpha in (0, 1]
// (alpha = 1: no filtering). The first sample after construction or Reset
// initialises w_f.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/robot_model.h"

namespace wbc::controllers {

class ContactWrenches {
 public:
  // `frames`: sensor frames (RobotModel frame names). Throws
  // std::invalid_argument for an unknown frame (listing the frames) or alpha
  // outside (0, 1].
  ContactWrenches(const model::RobotModel& robot, std::vector<std::string> frames, double alpha);

  int size() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<int>& frames() const { return frames_; }  // RobotModel frame indices
  double alpha() const { return alpha_; }
  // Index of a sensor frame, -1 if it is not one. No allocation.
  int Index(const std::string& frame) const;

  // A new measurement (force N, torque N m, sensor axes); filtered. No allocation.
  void SetMeasured(int contact, const Eigen::Vector3d& force_S, const Eigen::Vector3d& torque_S);
  void Reset();

  // Rotates the filtered wrenches to world at the robot's last Update and
  // forms sum_c J_c^T w_c. No allocation.
  void Update(const model::RobotModel& robot);

  const model::Vector6d& filtered(int contact) const { return w_S_[contact]; }  // sensor axes
  const std::vector<model::Vector6d>& world() const { return w_W_; }  // last Update
  const Eigen::VectorXd& generalized_force() const { return tau_c_; }  // (nv) last Update

 private:
  std::vector<std::string> names_;
  std::vector<int> frames_;
  double alpha_;
  std::vector<model::Vector6d> w_S_, w_W_;
  std::vector<bool> has_measurement_;
  Eigen::VectorXd tau_c_;  // (nv)
  Eigen::MatrixXd J_;      // (6 x nv) scratch
};

}  // namespace wbc::controllers
