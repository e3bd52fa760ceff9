#include "controllers/solvers/qp_problem.h"

#include <limits>
#include <stdexcept>
#include <string>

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

void QpProblem::CheckSizes(const char* who) const {
  const auto n = H.rows();
  const auto m_eq = A_eq.rows();
  const auto m_in = C.rows();
  const bool ok = H.cols() == n && g.size() == n && (m_eq == 0 || A_eq.cols() == n) &&
                  b_eq.size() == m_eq && (m_in == 0 || C.cols() == n) && l.size() == m_in &&
                  u.size() == m_in && lb.size() == n && ub.size() == n;
  if (ok) return;
  auto dims = [](const Eigen::MatrixXd& m) {
    return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
  };
  throw std::invalid_argument(std::string(who) + ": inconsistent QpProblem sizes (H " + dims(H) +
                              ", g " + std::to_string(g.size()) + ", A_eq " + dims(A_eq) +
                              ", b_eq " + std::to_string(b_eq.size()) + ", C " + dims(C) + ", l " +
                              std::to_string(l.size()) + ", u " + std::to_string(u.size()) +
                              ", lb " + std::to_string(lb.size()) + ", ub " +
                              std::to_string(ub.size()) + "); use QpProblem::Resize(n, m_eq, m_in)");
}

}  // namespace wbc::controllers
