#pragma once
// Joint speed limits |qd_j| <= vmax_j on the actuated dofs (the floating base
// is unbounded), as bounds lb <= x <= ub.
//
//   velocity level:      -vmax <= qd* <= vmax
//   acceleration level:  (-vmax - qd) / dT <= qdd <= (vmax - qd) / dT
//     (never lb > ub: the width is 2 vmax / dT; a joint above its limit is
//     asked to slow down to it in one step.)
//
// vmax_j is the URDF velocity limit, or Config::limit for every joint when
// that is > 0 (the paper's squat: 0.6 rad/s), capped by neither.
//
// Relaxable, at stage 1 (constraint.h), by at most half the lowest vmax
// (rad/s; at the acceleration level that over dT): a joint that gravity
// drags past its limit (its servo lags) while it carries a load near its
// torque limit cannot be braked back to the limit within the torque rows;
// the stack then lets its command exceed the velocity limit a little, not
// the torque. Where half again is not enough, the torque rows relax
// (stage 2) and the velocity limits hold.

#include <vector>

#include <Eigen/Core>

#include "controllers/constraints/constraint.h"

namespace wbc::controllers {

class JointVelocityLimits : public Constraint {
 public:
  struct Config {
    double limit = 0.0;  // rad/s; > 0 replaces every URDF limit, 0 keeps them
  };

  // Throws std::invalid_argument for limit < 0 or a URDF limit <= 0 in use.
  JointVelocityLimits(std::string name, Config config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;
  int relaxation_stage() const override { return 1; }
  double relaxation_limit() const override { return relaxation_limit_; }

  // Sets vmax of one joint (rad/s, > 0); throws std::invalid_argument.
  void SetJointLimit(const model::RobotModel& robot, const std::string& joint, double vmax);
  const Eigen::VectorXd& vmax() const { return vmax_; }  // (num_joints) rad/s

 private:
  Eigen::VectorXd vmax_;
  std::vector<int> dof_;
  double relaxation_limit_ = 0.0;  // set by Update
};

}  // namespace wbc::controllers
