#pragma once
// A strict-priority stack of task levels under global constraints.
//
// Level k (0 = highest) solves
//   min  sum_t w_t ||A_t x - b_t||^2 + eps_k ||x||^2
//   s.t. A_j x = A_j x_j*  for every higher level j < k  (optimality kept;
//        the stacked rows are compressed by a rank-revealing QR first)
//        l <= C x <= u, lb <= x <= ub                       (all constraints)
// where A_t, b_t come from each task through BuildTaskRows (gains, row
// selection, joint mask, weight applied there, in one place).
//
// When a level is infeasible the stack applies one defined relaxation: the
// rows of every relaxable constraint (the torque limits) leave the
// constraints and become a soft task above level 0, and the stack solves
// again from level 0. The result says so (kRelaxed) and names the rows.
// The output x is always finite: if even the relaxed stack fails, x is the
// last finite solution of the highest levels that did solve, or zero.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/constraints/constraint.h"
#include "controllers/control_context.h"
#include "controllers/solvers/qp_solver.h"
#include "controllers/tasks/task.h"
#include "model/robot_model.h"

namespace wbc::controllers {

struct StackOptions {
  SolverOptions solver;             // back-end for every level
  double regularisation = 1e-6;     // eps_k of every level, >= 0
  double rank_tolerance = 1e-9;     // QR threshold for optimality rows, > 0
};

enum class StackStatus {
  kSolved,      // every level solved with all constraints
  kRelaxed,     // solved after the torque rows became a soft task
  kInfeasible,  // even the relaxed stack failed; x is a safe fallback
  kMaxIter,     // a level hit its iteration limit; x is its last iterate
  kError,       // numerical failure; x is a safe fallback
};
const char* ToString(StackStatus status);

struct LevelResult {
  SolverStatus status = SolverStatus::kNumericalError;
  int iterations = 0;
  double time_us = 0.0;
  double residual = 0.0;  // sum_t w_t ||A_t x - b_t||^2 at the final x
  std::vector<int> infeasible_rows;  // rows of the stacked constraint matrix
};

struct StackResult {
  Eigen::VectorXd x;  // (nv) qd* or qdd
  StackStatus status = StackStatus::kError;
  std::vector<LevelResult> levels;
  // Names of the constraints whose rows were relaxed this tick (empty if none).
  std::vector<std::string> relaxed_constraints;
};

class Stack {
 public:
  Stack(StackOptions options, int nv);
  ~Stack();

  // Appends a level below the existing ones. Throws if `tasks` is empty.
  void AddLevel(std::vector<std::unique_ptr<Task>> tasks);
  void AddConstraint(std::unique_ptr<Constraint> constraint);

  int num_levels() const;
  // nullptr when there is no such task / constraint.
  Task* FindTask(const std::string& name);
  Constraint* FindConstraint(const std::string& name);
  const std::vector<std::vector<std::unique_ptr<Task>>>& levels() const { return levels_; }
  const std::vector<std::unique_ptr<Constraint>>& constraints() const { return constraints_; }

  // Updates every task and active constraint for the robot's current state,
  // then solves level by level.
  const StackResult& Solve(const model::RobotModel& robot, const ControlContext& context);

 private:
  struct Impl;
  StackOptions options_;
  int nv_;
  std::vector<std::vector<std::unique_ptr<Task>>> levels_;
  std::vector<std::unique_ptr<Constraint>> constraints_;
  std::unique_ptr<Impl> impl_;
  StackResult result_;
};

}  // namespace wbc::controllers
