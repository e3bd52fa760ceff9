#pragma once
// Test support for the stack: a task and a constraint with constant matrices,
// so that the stack can be tested without a robot.

#include <limits>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "controllers/constraints/constraint.h"
#include "controllers/tasks/task.h"

namespace wbc::test {

// A task whose J, e and feed-forwards are set by the test; Update() keeps them.
class ConstantTask final : public controllers::Task {
 public:
  ConstantTask(controllers::TaskConfig config, const Eigen::MatrixXd& J, const Eigen::VectorXd& e)
      : Task(std::move(config), static_cast<int>(J.rows())) {
    J_ = J;
    e_ = e;
  }
  void Update(const model::RobotModel&, const controllers::ControlContext&) override {}
  Eigen::VectorXd& mutable_feedforward() { return xdot_ff_; }
  Eigen::VectorXd& mutable_feedforward_acceleration() { return a_ff_; }
  Eigen::VectorXd& mutable_bias_acceleration() { return Jdot_v_; }
};

// l <= C x <= u and lb <= x <= ub, fixed by the test.
class ConstantConstraint final : public controllers::Constraint {
 public:
  // relaxable: relaxed at stage 1 (set_relaxation_stage for others).
  ConstantConstraint(std::string name, bool relaxable, int nv)
      : Constraint(std::move(name)), stage_(relaxable ? 1 : 0) {
    const double inf = std::numeric_limits<double>::infinity();
    C_.resize(0, nv);
    l_.resize(0);
    u_.resize(0);
    lb_ = Eigen::VectorXd::Constant(nv, -inf);
    ub_ = Eigen::VectorXd::Constant(nv, inf);
  }
  void Update(const model::RobotModel&, const controllers::ControlContext&) override { ++updates_; }
  int updates() const { return updates_; }
  int relaxation_stage() const override { return stage_; }
  void set_relaxation_stage(int stage) { stage_ = stage; }
  double relaxation_limit() const override { return limit_; }
  void set_relaxation_limit(double limit) { limit_ = limit; }
  void SetRows(const Eigen::MatrixXd& C, const Eigen::VectorXd& l, const Eigen::VectorXd& u) {
    C_ = C;
    l_ = l;
    u_ = u;
  }
  void SetBounds(const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
    lb_ = lb;
    ub_ = ub;
  }

 private:
  int stage_;
  int updates_ = 0;
  double limit_ = std::numeric_limits<double>::infinity();
};

}  // namespace wbc::test
