#pragma once
// A constraint on the decision variable x (qd* or qdd, nv):
//   l <= C x <= u   and/or   lb <= x <= ub.
// Update() fills both for the current state and time step; a constraint that
// has no rows of one kind leaves them empty (0 rows) or its bounds infinite.

#include <limits>
#include <string>

#include <Eigen/Core>

#include "controllers/control_context.h"
#include "model/robot_model.h"

namespace wbc::controllers {

class Constraint {
 public:
  explicit Constraint(std::string name) : name_(std::move(name)) {}
  virtual ~Constraint() = default;

  virtual void Update(const model::RobotModel& robot, const ControlContext& context) = 0;

  const std::string& name() const { return name_; }
  bool active() const { return active_; }
  void set_active(bool active) { active_ = active; }
  // When a level is infeasible the stack may turn a constraint's rows into
  // a top-priority soft task, stage by stage: first the stage-1
  // constraints' rows alone, then, if that relaxation is infeasible, the
  // stage-2 constraints' alone, and so on (stack.h). 0: never relaxed (the
  // default). The joint velocity limits are stage 1, by at most
  // relaxation_limit(), and the torque limits stage 2: where the two
  // conflict, the command exceeds a velocity limit a little rather than a
  // torque limit.
  virtual int relaxation_stage() const { return 0; }
  bool relaxable() const { return relaxation_stage() > 0; }
  // The most a relaxation may move any of the rows' or bounds' limits, in
  // their units (> 0; infinite: unbounded, the default).
  virtual double relaxation_limit() const { return std::numeric_limits<double>::infinity(); }

  const Eigen::MatrixXd& C() const { return C_; }   // (m x nv)
  const Eigen::VectorXd& l() const { return l_; }   // (m)
  const Eigen::VectorXd& u() const { return u_; }   // (m)
  const Eigen::VectorXd& lb() const { return lb_; }  // (nv), -inf when unbounded
  const Eigen::VectorXd& ub() const { return ub_; }  // (nv), +inf when unbounded

 protected:
  // Sizes the members for nv variables: no rows, infinite bounds.
  void ResetRowsAndBounds(int nv) {
    const double inf = std::numeric_limits<double>::infinity();
    lb_ = Eigen::VectorXd::Constant(nv, -inf);
    ub_ = Eigen::VectorXd::Constant(nv, inf);
    C_.resize(0, nv);
    l_.resize(0);
    u_.resize(0);
  }

  std::string name_;
  bool active_ = true;
  Eigen::MatrixXd C_;
  Eigen::VectorXd l_, u_, lb_, ub_;
};

}  // namespace wbc::controllers
