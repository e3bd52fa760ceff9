#pragma once
// A strict-priority stack of task levels under global constraints.
//
// Level k (0 = highest) solves
//   min  sum_t w_t ||A_t x - b_t||^2 + eps_k ||x||^2
//   s.t. A_j x = A_j x_j*  for every higher level j < k  (optimality kept;
//        eliminated through a null-space basis)
//        l <= C x <= u, lb <= x <= ub                       (all constraints)
// where A_t, b_t come from each task through BuildTaskRows (gains, row
// selection, joint mask, weight applied there, in one place).
//
// When a level is infeasible the stack applies one defined relaxation: the
// rows of the relaxable constraints leave the constraints and become a soft
// task above level 0, and the stack solves again from level 0. It goes by
// stages (Constraint::relaxation_stage): the stage-1 constraints' rows
// alone first (the joint velocity limits, by at most their
// relaxation_limit), then, if that relaxation level is infeasible, the
// stage-2 constraints' alone (the torque limits), and so on. The result
// says so (kRelaxed) and names the constraints relaxed.
// The output x is always finite: if even the relaxed stack fails, x is the
// last finite solution of the highest levels that did solve, or zero.
//
// How: each level is a QP over the directions the levels above leave free
// (null_space_chain.h, level_problem.h); a level whose unconstrained
// minimum meets its constraints needs no back-end; the relaxation level is
// described in stack.cc. An infeasible level's rows are reported in terms
// of C (LevelResult::infeasible_rows).
//
// Allocation: once task, constraint and level sizes are stable (the ranks
// included), the stack's own work allocates nothing; every level reserves
// its back-end's work arrays (QpSolver::Reserve) each tick, also while its
// unconstrained minimum is enough, so that a back-end that can promise it
// (active-set) does not allocate on the first tick that needs it. Ipopt
// allocates in every solve, and a relaxation tick allocates: it stacks the
// constraints three ways (all, the hard ones, the hard ones and the relaxed
// rows), and the levels' problems change size with them.
// Not thread-safe.

#include <functional>
#include <memory>
#include <string>
#include <utility>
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
  kRelaxed,     // solved after a relaxable constraint's rows became a soft task
  kInfeasible,  // even the relaxed stack failed; x is a safe fallback
  kMaxIter,     // a level hit its iteration limit; x is its last iterate
  kError,       // numerical failure; x is a safe fallback
};
const char* ToString(StackStatus status);

struct LevelResult {
  SolverStatus status = SolverStatus::kNumericalError;  // meaningless if skipped
  int iterations = 0;
  double time_us = 0.0;   // wall time of building and solving this level
  double residual = 0.0;  // sum_t w_t ||A_t x - b_t||^2 at the final x
  // Rows of the stacked constraint matrix C of this level (0-based, as
  // stacked: active constraints in the order added; in a relaxed solve the
  // non-relaxable rows first, then the relaxed rows R). An entry m_in + i
  // means variable i's bounds: they disagree (lb(i) > ub(i)), or they are in
  // the back-end's infeasibility certificate. Ascending.
  std::vector<int> infeasible_rows;
  bool skipped = false;  // a higher level failed, this one was not solved
  Eigen::VectorXd x;     // (nv) x_k*, this level's own solution (if solved)
  int equality_rank = 0;  // rank r of the higher levels' optimality rows
                          // (the level's problem has nv - r variables)
};

struct StackResult {
  Eigen::VectorXd x;  // (nv) qd* or qdd
  StackStatus status = StackStatus::kError;
  std::vector<LevelResult> levels;
  // Names of the constraints whose rows were relaxed this tick (empty if
  // none): those of the stage the relaxation stopped at, in the order added
  // (also when it then failed: status kInfeasible / kError).
  std::vector<std::string> relaxed_constraints;
  // The relaxation level (meaningful when relaxation_tried; its x is
  // (nv + m_r): x then the slacks s; levels[] then describe the relaxed
  // pass), and the wall time of the whole call, task and constraint updates
  // included, in microseconds.
  bool relaxation_tried = false;
  LevelResult relaxation;
  // When relaxation_tried: the level that was infeasible in the first pass
  // and its infeasible rows (as LevelResult::infeasible_rows).
  int infeasible_level = -1;
  std::vector<int> infeasible_rows;
  double time_us = 0.0;
};

class Stack {
 public:
  // nv > 0 variables. Throws std::invalid_argument if nv <= 0,
  // regularisation < 0 or rank_tolerance <= 0.
  Stack(StackOptions options, int nv);
  ~Stack();

  // Appends a level below the existing ones and makes its back-end with
  // MakeQpSolver(options.solver). Throws std::invalid_argument if `tasks` is
  // empty or holds a nullptr, or for an unknown back-end.
  void AddLevel(std::vector<std::unique_ptr<Task>> tasks);
  void AddConstraint(std::unique_ptr<Constraint> constraint);

  int num_levels() const;
  // nullptr when there is no such task / constraint.
  Task* FindTask(const std::string& name);
  Constraint* FindConstraint(const std::string& name);
  const std::vector<std::vector<std::unique_ptr<Task>>>& levels() const;
  const std::vector<std::unique_ptr<Constraint>>& constraints() const;

  // Updates every task (inactive ones too, so that they can notice being
  // switched off) and every constraint (inactive ones too: their
  // predictions are reported either way) for the robot's current state, maps
  // disabled_joints to dofs on the first call (they are fixed once loaded),
  // then solves level by level.
  // Throws std::invalid_argument (a broken invariant, see task_rows.h) if a
  // task's or constraint's matrices have the wrong size.
  const StackResult& Solve(const model::RobotModel& robot, const ControlContext& context);

  // The result of the last Solve or SolveUpdated.
  const StackResult& result() const;

  // Solves with the tasks and constraints as they are (no Update calls), for
  // callers that update them themselves (tests, tools). v (nv) is the
  // generalised velocity (read at acceleration level only). disabled_joints
  // use the dofs mapped by the last Solve(robot, ...); throws
  // std::logic_error if an active task has disabled joints that were never
  // mapped.
  const StackResult& SolveUpdated(const Eigen::Ref<const Eigen::VectorXd>& v,
                                  const ControlContext& context);

  // Called for every level whose answer the stack takes (solved, or at its
  // iteration limit), in each pass over the levels (the first and, after a
  // relaxation, the relaxed one; not for the relaxation level itself), with
  // the level's problem in y (level_problem.h; H filled also when the
  // unconstrained minimum answered) and the y taken, for cross-checks and
  // tools. It runs inside the level's timed section (LevelResult::time_us).
  // Empty (the default): not called.
  using LevelObserver =
      std::function<void(int level, const QpProblem& problem, const Eigen::VectorXd& y)>;
  void SetLevelObserver(LevelObserver observer);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wbc::controllers
