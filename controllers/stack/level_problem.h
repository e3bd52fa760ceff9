#pragma once
// One level of the stack as the QP its back-end solves.
//
// Level k, with x = x_{k-1}* + Z_k y (null_space_chain.h; level 0: y = x,
// Z_0 = I), minimises its task rows' squared error plus eps ||x||^2 over y:
//     H = (A Z)^T (A Z) + eps I,  g = -(A Z)^T (b - A x_{k-1}*) + eps Z^T x_{k-1}*
// with A, b the level's task rows stacked (already weighted, task_rows.h),
// i.e. half the level's cost with Z^T Z = I; no equalities (the levels
// above are kept by Z). For k > 0 the constraints become rows
//     l - C x_{k-1}* <= C Z y <= u - C x_{k-1}*,
//     lb_i - x_{k-1,i}* <= Z_i y <= ub_i - x_{k-1,i}*   (each bounded i)
// and y has no bounds; level 0 keeps the bounds as bounds.
//
// Speed, without changing the answer: the tasks whose rows are a selection
// of dofs (a postural task) come first and are projected as scaled rows of
// Z; A and C are projected together as G = [A; C]; H is built only when
// asked (BuildHessian), since the unconstrained minimum seldom needs it.
//
// Before calling a back-end, the stack tries the level's unconstrained
// minimum (UnconstrainedMinimum): when it meets every row and bound within
// the back-end's tolerance it is the optimum of the strictly convex level.
//
// Nothing here allocates once the sizes (rows, constraints, n_k) are stable.

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "controllers/solvers/qp_solver.h"
#include "controllers/stack/null_space_chain.h"
#include "controllers/stack/task_rows.h"

namespace wbc::controllers {

// The constraints of a pass over the levels: the rows C, l, u of every
// constraint in force stacked in order, and the intersection of their
// bounds (lb = max, ub = min).
struct StackedConstraints {
  Eigen::MatrixXd C;          // (m_in x nv)
  Eigen::VectorXd l, u;       // (m_in)
  Eigen::VectorXd lb, ub;     // (nv)
  std::vector<int> bounded;   // the variables with a finite lb or ub, ascending
  int rows() const { return static_cast<int>(C.rows()); }
};

// A level's QP in y and the arrays that build it, kept from tick to tick.
struct LevelProblem {
  QpProblem qp;               // in y (n_k variables)
  int m = 0;                  // the level's task rows
  Eigen::MatrixXd G;          // [A; C] (k = 0: A), A's rows in the order below
  Eigen::MatrixXd GZ;         // G Z_k (k = 0: G); the top m rows are A Z
  Eigen::VectorXd Gx;         // G x_{k-1}* (k > 0)
  Eigen::VectorXd b;          // b - A x_{k-1}*, in G's row order
  Eigen::VectorXd c;          // Z_k^T x_{k-1}* (k > 0)
  std::vector<int> selection_columns;  // the nonzero column of each selection row (-1: none)
  std::vector<char> selection;         // per task: its rows are a selection (first in G)
  bool hessian_built = false;          // qp.H filled for these rows

  int n() const { return qp.num_variables(); }  // n_k
  Eigen::Block<const Eigen::MatrixXd> AZ() const { return GZ.topRows(m); }
};

// Level k's problem from its tasks' rows, the pass's constraints, the chain
// (free_directions(k) > 0) and the higher levels' solution x_{k-1}* (k > 0),
// leaving H for BuildHessian.
void BuildLevelProblem(const std::vector<TaskRows>& tasks, const StackedConstraints& constraints,
                       const NullSpaceChain& chain, int k, const Eigen::VectorXd& x_above,
                       double regularisation, LevelProblem& out);

// H = (A Z)^T (A Z) + eps I (both triangles); sets hessian_built.
void BuildHessian(double regularisation, LevelProblem& level);

// The level's unconstrained minimum y0 = -H^-1 g. With B = A Z (m x n):
//   y0 = B^T (B B^T + eps I)^-1 (b + B c) - c   when m < n and eps > 0
// (an m x m Cholesky instead of n x n), else by the Cholesky of H.
class UnconstrainedMinimum {
 public:
  // True if y0 is finite and meets every row and bound of level.qp within
  // `tolerance` (violation > tolerance * max(1, |bound|), the active-set's
  // rule). k: the level (0: no c).
  bool Solve(int k, double regularisation, double tolerance, LevelProblem& level);
  const Eigen::VectorXd& y() const { return y_; }

 private:
  Eigen::MatrixXd K_;  // (m x m) B B^T + eps I
  // Of K or of H. Built from an empty matrix, not default-constructed:
  // Eigen 3.4's LLT() leaves its status uninitialised, and moving it (the
  // stack's levels in a growing vector) read it (UB, UBSan).
  Eigen::LLT<Eigen::MatrixXd> llt_{Eigen::MatrixXd()};
  Eigen::VectorXd t_;   // (m)
  Eigen::VectorXd y_;   // (n)
  Eigen::VectorXd Cy_;  // (rows of the level's qp)
};

// When a level tries its unconstrained minimum: every tick while it
// answers; after a failed try the next 3 ticks go straight to the back-end
// (a level held by its constraints usually stays so), twice as many after
// each further failure in a row, up to 24. The answer is the same either
// way, only the work differs.
class ShortcutSchedule {
 public:
  // Whether to try this tick (counts down a pause).
  bool ShouldTry();
  void Record(bool answered);

 private:
  static constexpr int kFirstPause = 3;
  static constexpr int kMaxPause = 24;
  int pause_ = 0;
  int backoff_ = kFirstPause;
};

}  // namespace wbc::controllers
