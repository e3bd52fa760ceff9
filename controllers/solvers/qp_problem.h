#pragma once
// The plain problem a back-end solves; it knows nothing of tasks or robots.
//
//   min_x  1/2 x^T H x + g^T x
//   s.t.   A_eq x = b_eq
//          l <= C x <= u        (entries may be -inf / +inf)
//          lb <= x <= ub        (entries may be -inf / +inf)

#include <string>
#include <vector>

#include <Eigen/Core>

namespace wbc::controllers {

struct QpProblem {
  Eigen::MatrixXd H;     // (n x n) symmetric positive semidefinite
  Eigen::VectorXd g;     // (n)
  Eigen::MatrixXd A_eq;  // (m_eq x n), full row rank (the stack compresses)
  Eigen::VectorXd b_eq;  // (m_eq)
  Eigen::MatrixXd C;     // (m_in x n)
  Eigen::VectorXd l, u;  // (m_in)
  Eigen::VectorXd lb, ub;  // (n)

  int num_variables() const { return static_cast<int>(H.rows()); }
  int num_equalities() const { return static_cast<int>(A_eq.rows()); }
  int num_inequalities() const { return static_cast<int>(C.rows()); }
  // Resizes every member for n variables, m_eq equalities and m_in
  // inequalities, and fills them with the neutral values (zeros, infinite
  // bounds). Allocates only when a size changes.
  void Resize(int n, int m_eq, int m_in);
  // The same sizes as Resize, but the entries are left as they are (stale or
  // uninitialised): for callers that write every entry afterwards, each tick
  // (the stack's levels), where Resize's fill would be wasted work.
  // Allocates only when a size changes.
  void ResizeForOverwrite(int n, int m_eq, int m_in);
  // Throws std::invalid_argument, naming `who` and every size, unless the
  // members agree (H n x n, g n, A_eq m_eq x n, b_eq m_eq, C m_in x n, l and
  // u m_in, lb and ub n).
  void CheckSizes(const char* who) const;
};

// The multipliers at a solution, in one sign convention for every back-end:
//   H x + g + A_eq^T lambda_eq + C^T lambda_in - z_lower + z_upper = 0,
//   z_lower, z_upper >= 0;  lambda_in(i) <= 0 when row i sits on l(i),
//   >= 0 when it sits on u(i); zero for inactive constraints.
struct QpMultipliers {
  Eigen::VectorXd lambda_eq;  // (m_eq)
  Eigen::VectorXd lambda_in;  // (m_in)
  Eigen::VectorXd z_lower;    // (n)
  Eigen::VectorXd z_upper;    // (n)
};

enum class SolverStatus {
  kSolved,           // optimal within tolerance
  kInfeasible,       // constraints cannot be met; infeasible_rows says which
  kMaxIterations,    // iteration limit hit; x is the last iterate
  kNumericalError,   // the back-end failed; x is not to be used
};
const char* ToString(SolverStatus status);

struct QpSolution {
  Eigen::VectorXd x;  // (n)
  SolverStatus status = SolverStatus::kNumericalError;
  int iterations = 0;
  double objective = 0.0;  // 1/2 x^T H x + g^T x at x
  // When kInfeasible: the rows of C (0-based) the back-end holds responsible.
  std::vector<int> infeasible_rows;
  // When kInfeasible, from back-ends that can tell (active-set): the bounds
  // (variable indices, 0-based) and the rows of A_eq in the certificate.
  // Empty otherwise.
  std::vector<int> infeasible_bounds;
  std::vector<int> infeasible_equalities;
};

}  // namespace wbc::controllers
