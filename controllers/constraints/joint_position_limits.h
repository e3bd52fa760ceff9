#pragma once
// Joint range limits of the actuated joints as bounds lb <= x <= ub on their
// dofs (the floating base is unbounded), from the URDF lower/upper limits.
//
// Velocity level (x = qd*):
//   gain (q_min - q) / dT <= qd* <= gain (q_max - q) / dT
// so that one step q + qd* dT stays inside the range, closing at most the
// fraction `gain` of the remaining distance per tick.
// Acceleration level (x = qdd): the next position in range under the
// semi-implicit Euler step that MuJoCo and the open-loop integration use,
// qd+ = qd + qdd dT, q+ = q + qd+ dT = q + qd dT + qdd dT^2 (not the exact
// dT^2/2 of constant acceleration, which that step would overshoot):
//   gain (q_min - q - qd dT) / dT^2 <= qdd <= gain (q_max - q - qd dT) / dT^2
// (one-step look-ahead; with small dT it brakes late, so pair it with
// JointVelocityLimits).
//
// Never infeasible on its own: a joint outside its range gets bounds that
// exclude moving further out and move it back in at a bounded rate,
// recovery_velocity (rad/s; at acceleration level, the acceleration that
// reaches that rate within one step). Below q_min, for example:
//   velocity:      lb = min(gain (q_min - q)/dT, v_rec) > 0, ub = max(ub, lb)
//   acceleration:  lb = min(formula, (v_rec - qd)/dT),       ub = max(ub, lb)
// so lb <= ub always. Keep v_rec below the joint velocity limits, or the
// two constraints together may conflict.

#include <vector>

#include <Eigen/Core>

#include "controllers/constraints/constraint.h"

namespace wbc::controllers {

class JointPositionLimits : public Constraint {
 public:
  struct Config {
    double gain = 1.0;               // fraction of the distance per tick, in (0, 1]
    double recovery_velocity = 0.1;  // rad/s, > 0: speed back into the range
  };

  // Throws std::invalid_argument for a config outside the ranges above.
  JointPositionLimits(std::string name, Config config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;

  const Config& config() const { return cfg_; }
  const Eigen::VectorXd& q_min() const { return q_min_; }  // (num_joints) rad
  const Eigen::VectorXd& q_max() const { return q_max_; }  // (num_joints) rad

 private:
  Config cfg_;
  Eigen::VectorXd q_min_, q_max_;
  std::vector<int> qpos_, dof_;
};

}  // namespace wbc::controllers
