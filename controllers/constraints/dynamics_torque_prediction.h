#pragma once
// The torques the robot dynamics imply for a candidate x, as the reference
// paper writes them (section 3; project sign, contact_generalized_force.h):
//
//   M qdd + h = S^T tau + sum_c J_c^T w_c
//   => tau = S (M qdd - D),  D = -h + sum_c J_c^T w_c               (nv)
//   acceleration level, eq. (5), x = qdd:   tau(x) = S M x - S D
//   velocity level, eq. (6)-(7), x = qd*:   tau(x) = S M (x - qd) / dT - S D
//
// with every actuated row's full row of M (the floating-base columns
// included), the model's state (robot.q(), robot.v()), qd = robot.v()
// through a first-order filter (velocity_alpha), and dT the control period
// or `horizon_s` when set: the time over which qd is taken to reach qd*.
// The wrench term is given (ContactWrenches::generalized_force()).

#include <vector>

#include <Eigen/Core>

#include "controllers/control_context.h"
#include "model/robot_model.h"

namespace wbc::controllers {

class DynamicsTorquePrediction {
 public:
  // horizon_s: > 0, or 0 for the control period; velocity_alpha in (0, 1].
  // Throws std::invalid_argument outside those ranges.
  DynamicsTorquePrediction(const model::RobotModel& robot, double horizon_s, double velocity_alpha);

  // contact_force (nv): sum_c J_c^T w_c at the robot's last Update. No allocation.
  void Update(const model::RobotModel& robot, const ControlContext& context,
              const Eigen::Ref<const Eigen::VectorXd>& contact_force);
  // Restarts the velocity filter at the next Update.
  void Reset() { has_velocity_ = false; }

  // tau(x) = slope x + offset, last Update.
  const Eigen::MatrixXd& slope() const { return slope_; }    // (num_joints x nv)
  const Eigen::VectorXd& offset() const { return offset_; }  // (num_joints)
  // Eq. (8)'s ingredients: S D, S M qd (num_joints) and dT (velocity level).
  const Eigen::VectorXd& D_actuated() const { return D_a_; }
  const Eigen::VectorXd& Mqd_actuated() const { return Mqd_a_; }
  double dt_s() const { return dt_s_; }
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> tau) const;

 private:
  double horizon_s_;
  double velocity_alpha_;
  std::vector<int> dof_;
  Eigen::MatrixXd slope_;
  Eigen::VectorXd offset_, D_a_, Mqd_a_;  // (num_joints)
  Eigen::VectorXd qd_f_;                  // (nv) filtered velocity
  bool has_velocity_ = false;
  double dt_s_ = 0.001;
};

}  // namespace wbc::controllers
