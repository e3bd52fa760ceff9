#include "controllers/solvers/qp_problem.h"

#include <limits>

namespace wbc::controllers {

void QpProblem::Resize(int n, int m_eq, int m_in) {
  const double inf = std::numeric_limits<double>::infinity();
  // Eigen's resize() keeps the allocation when the size is unchanged.
  H.setZero(n, n);
  g.setZero(n);
  A_eq.setZero(m_eq, n);
  b_eq.setZero(m_eq);
  C.setZero(m_in, n);
  l.setConstant(m_in, -inf);
  u.setConstant(m_in, inf);
  lb.setConstant(n, -inf);
  ub.setConstant(n, inf);
}

void QpProblem::ResizeForOverwrite(int n, int m_eq, int m_in) {
  H.resize(n, n);
  g.resize(n);
  A_eq.resize(m_eq, n);
  b_eq.resize(m_eq);
  C.resize(m_in, n);
  l.resize(m_in);
  u.resize(m_in);
  lb.resize(n);
  ub.resize(n);
}

const char* ToString(SolverStatus status) {
  switch (status) {
    case SolverStatus::kSolved:
      return "solved";
    case SolverStatus::kInfeasible:
      return "infeasible";
    case SolverStatus::kMaxIterations:
      return "max_iterations";
    case SolverStatus::kNumericalError:
      return "numerical_error";
  }
  return "unknown";
}

}  // namespace wbc::controllers
