#include "controllers/stack/level_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wbc::controllers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// True if every row of A has at most one nonzero entry (a selection of
// dofs); then appends, per row, the column of that entry (-1 for a zero
// row) to `columns`. Otherwise leaves `columns` as it was.
bool AppendSelectionColumns(const Eigen::MatrixXd& A, std::vector<int>& columns) {
  const std::size_t start = columns.size();
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    int column = -1;
    for (Eigen::Index c = 0; c < A.cols(); ++c) {
      if (A(i, c) == 0.0) continue;
      if (column >= 0) {
        columns.resize(start);
        return false;
      }
      column = static_cast<int>(c);
    }
    columns.push_back(column);
  }
  return true;
}

// G's task rows and b: the selection tasks first, then the others.
void StackTaskRows(const std::vector<TaskRows>& tasks, LevelProblem& lp) {
  const int num_tasks = static_cast<int>(tasks.size());
  lp.selection.resize(num_tasks);
  lp.selection_columns.clear();
  for (int t = 0; t < num_tasks; ++t) {
    lp.selection[t] = tasks[t].rows() > 0 && AppendSelectionColumns(tasks[t].A, lp.selection_columns);
  }
  int row = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (int t = 0; t < num_tasks; ++t) {
      const TaskRows& rows = tasks[t];
      const int mt = rows.rows();
      if (mt == 0 || static_cast<bool>(lp.selection[t]) != (pass == 0)) continue;
      lp.G.middleRows(row, mt) = rows.A;
      lp.b.segment(row, mt) = rows.b;
      row += mt;
    }
  }
}

// Level 0: y = x, the constraints as they are.
void BuildTopLevel(const StackedConstraints& cons, int n, LevelProblem& lp) {
  QpProblem& p = lp.qp;
  lp.GZ.resize(lp.m, n);
  lp.GZ = lp.G;
  p.ResizeForOverwrite(n, 0, cons.rows());
  if (lp.m > 0) {
    p.g.noalias() = -lp.G.transpose() * lp.b;
  } else {
    p.g.setZero();
  }
  p.C = cons.C;
  p.l = cons.l;
  p.u = cons.u;
  p.lb = cons.lb;
  p.ub = cons.ub;
}

}  // namespace

void BuildLevelProblem(const std::vector<TaskRows>& tasks, const StackedConstraints& cons,
                       const NullSpaceChain& chain, int k, const Eigen::VectorXd& x_above,
                       double eps, LevelProblem& lp) {
  lp.hessian_built = false;
  const int n = chain.free_directions(k);
  const int nv = static_cast<int>(x_above.size());
  const int m_in = cons.rows();
  int m = 0;
  for (const TaskRows& rows : tasks) m += rows.rows();
  lp.m = m;
  const int m_g = k == 0 ? m : m + m_in;
  lp.G.resize(m_g, nv);
  lp.b.resize(m);
  StackTaskRows(tasks, lp);
  if (k == 0) {
    BuildTopLevel(cons, n, lp);
    return;
  }
  if (m_in > 0) lp.G.bottomRows(m_in) = cons.C;
  const Eigen::MatrixXd& Z = chain.basis(k);
  lp.GZ.resize(m_g, n);
  lp.Gx.resize(m_g);
  const int m_s = static_cast<int>(lp.selection_columns.size());
  for (int i = 0; i < m_s; ++i) {
    const int c = lp.selection_columns[i];
    if (c < 0) {
      lp.GZ.row(i).setZero();
      lp.Gx(i) = 0.0;
    } else {
      lp.GZ.row(i) = lp.G(i, c) * Z.row(c);
      lp.Gx(i) = lp.G(i, c) * x_above(c);
    }
  }
  const int m_rest = m_g - m_s;
  chain.Project(k, lp.G.bottomRows(m_rest), lp.GZ.bottomRows(m_rest));
  lp.Gx.tail(m_rest).noalias() = lp.G.bottomRows(m_rest) * x_above;
  lp.b -= lp.Gx.head(m);

  QpProblem& p = lp.qp;
  const int m_b = static_cast<int>(cons.bounded.size());
  p.ResizeForOverwrite(n, 0, m_in + m_b);
  p.lb.setConstant(-kInf);
  p.ub.setConstant(kInf);
  if (m > 0) {
    p.g.noalias() = -lp.GZ.topRows(m).transpose() * lp.b;
  } else {
    p.g.setZero();
  }
  lp.c.resize(n);
  lp.c.noalias() = Z.transpose() * x_above;
  p.g.noalias() += eps * lp.c;
  if (m_in > 0) {
    p.C.topRows(m_in) = lp.GZ.bottomRows(m_in);
    p.l.head(m_in) = cons.l - lp.Gx.tail(m_in);
    p.u.head(m_in) = cons.u - lp.Gx.tail(m_in);
  }
  for (int j = 0; j < m_b; ++j) {
    const int i = cons.bounded[j];
    p.C.row(m_in + j) = Z.row(i);
    p.l(m_in + j) = cons.lb(i) - x_above(i);
    p.u(m_in + j) = cons.ub(i) - x_above(i);
  }
}

void BuildHessian(double eps, LevelProblem& lp) {
  QpProblem& p = lp.qp;
  p.H.setZero();
  if (lp.m > 0) {
    // One triangle (half the products), then mirrored.
    p.H.selfadjointView<Eigen::Lower>().rankUpdate(lp.GZ.topRows(lp.m).transpose());
    for (int c = 1; c < lp.n(); ++c) p.H.col(c).head(c) = p.H.row(c).head(c).transpose();
  }
  p.H.diagonal().array() += eps;
  lp.hessian_built = true;
}

bool UnconstrainedMinimum::Solve(int k, double eps, double tol, LevelProblem& lp) {
  const QpProblem& p = lp.qp;
  const int n = lp.n();
  const int m = lp.m;
  y_.resize(n);
  if (m < n && eps > 0.0) {
    const auto B = lp.GZ.topRows(m);
    K_.resize(m, m);
    K_.noalias() = B * B.transpose();
    K_.diagonal().array() += eps;
    t_ = lp.b;
    if (k > 0) t_.noalias() += B * lp.c;
    llt_.compute(K_);
    if (llt_.info() != Eigen::Success) return false;
    llt_.solveInPlace(t_);
    y_.noalias() = B.transpose() * t_;
    if (k > 0) y_ -= lp.c;
  } else {
    BuildHessian(eps, lp);
    llt_.compute(p.H);
    if (llt_.info() != Eigen::Success) return false;
    y_ = -p.g;
    llt_.solveInPlace(y_);
  }
  if (!y_.allFinite()) return false;
  const int rows = p.num_inequalities();
  Cy_.resize(rows);
  if (rows > 0) Cy_.noalias() = p.C * y_;
  auto outside = [tol](double value, double lo, double hi) {
    return value < lo - tol * std::max(1.0, std::abs(lo)) ||
           value > hi + tol * std::max(1.0, std::abs(hi));
  };
  for (int i = 0; i < rows; ++i) {
    if (outside(Cy_(i), p.l(i), p.u(i))) return false;
  }
  for (int i = 0; i < n; ++i) {
    if (outside(y_(i), p.lb(i), p.ub(i))) return false;
  }
  return true;
}

bool ShortcutSchedule::ShouldTry() {
  if (pause_ == 0) return true;
  --pause_;
  return false;
}

void ShortcutSchedule::Record(bool answered) {
  if (answered) {
    backoff_ = kFirstPause;
  } else {
    pause_ = backoff_;
    backoff_ = std::min(2 * backoff_, kMaxPause);
  }
}

}  // namespace wbc::controllers
