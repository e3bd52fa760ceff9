#include "controllers/stack/stack.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>

#include "controllers/stack/null_space_basis.h"
#include "controllers/stack/task_rows.h"

namespace wbc::controllers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Ticks a level skips its unconstrained-minimum try after a failed one: 3,
// doubled after each further failure in a row up to 24, back to 3 after a
// success.
constexpr int kShortcutPause = 3;
constexpr int kMaxShortcutPause = 24;
using Clock = std::chrono::steady_clock;

double MicrosecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

// Which constraints a solve stacks.
enum class ConstraintMode {
  kAll,              // every active constraint, as given
  kHardOnly,         // the ones not relaxed at this stage (the relaxation level)
  kHardPlusRelaxed,  // the ones not relaxed, then the relaxed rows R
};

// How a pass over the levels ended.
enum class RunEnd { kAllSolved, kMaxIter, kInfeasible, kError };

// The stack's status after a pass over the levels; `solved` is what a pass
// in which every level solved means (kSolved, or kRelaxed after relaxation).
StackStatus ToStackStatus(RunEnd end, StackStatus solved) {
  switch (end) {
    case RunEnd::kAllSolved: return solved;
    case RunEnd::kMaxIter: return StackStatus::kMaxIter;
    case RunEnd::kError: return StackStatus::kError;
    case RunEnd::kInfeasible: return StackStatus::kInfeasible;
  }
  return StackStatus::kError;
}

// Appends the rows i with l(i) > u(i) and m_in + i for lb(i) > ub(i).
// Returns true if any.
bool FindInconsistentBounds(const Eigen::VectorXd& l, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& lb, const Eigen::VectorXd& ub,
                            std::vector<int>& rows) {
  const Eigen::Index m_in = l.size();
  for (Eigen::Index i = 0; i < m_in; ++i) {
    if (l(i) > u(i)) rows.push_back(static_cast<int>(i));
  }
  for (Eigen::Index i = 0; i < lb.size(); ++i) {
    if (lb(i) > ub(i)) rows.push_back(static_cast<int>(m_in + i));
  }
  return !rows.empty();
}

bool FindInconsistentBounds(const QpProblem& p, std::vector<int>& rows) {
  return FindInconsistentBounds(p.l, p.u, p.lb, p.ub, rows);
}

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

bool HasFiniteEntry(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isfinite(v(i))) return true;
  }
  return false;
}

void ResetLevelResult(LevelResult& r) {
  r.status = SolverStatus::kNumericalError;
  r.iterations = 0;
  r.time_us = 0.0;
  r.infeasible_rows.clear();
  r.skipped = true;
  r.equality_rank = 0;
}

}  // namespace

const char* ToString(StackStatus status) {
  switch (status) {
    case StackStatus::kSolved:
      return "solved";
    case StackStatus::kRelaxed:
      return "relaxed";
    case StackStatus::kInfeasible:
      return "infeasible";
    case StackStatus::kMaxIter:
      return "max_iter";
    case StackStatus::kError:
      return "error";
  }
  return "unknown";
}

struct Stack::Impl {
  struct Level {
    std::vector<TaskRows> rows;          // per task
    std::vector<std::vector<int>> dofs;  // per task: columns of its disabled joints
    std::vector<char> mapped;            // per task: dofs filled by Solve(robot)
    QpProblem problem;  // in y (n_k); level 0: y = x
    std::unique_ptr<QpSolver> solver;
    int n = 0;                // n_k = nv - r_k, the free directions left
    int m = 0;                // m_k, this level's task rows
    double row_scale = 0.0;   // largest row norm of the higher levels' rows
    NullSpaceBasis null_space;  // of A_{k-1} Z_{k-1} (k > 0)
    Eigen::MatrixXd Z;        // (nv x n_k) orthonormal null-space basis (k > 0)
    // Z = [D E]: the first `dense` columns D general, the others (level 1
    // only) the unit vectors e_c of the zero columns c of A_0
    // (null_space.zero_columns()), which products take as column copies.
    int dense = 0;
    Eigen::MatrixXd G;        // (m_k + m_in x nv) [A_k; C] (k = 0: A_k), A_k in the
                              // order of BuildLevelProblem
    Eigen::MatrixXd GZ;       // (m_k + m_in x n_k) G Z_k (k = 0: G); AZ = top m_k rows
    Eigen::VectorXd Gx;       // (m_k + m_in) G x_{k-1}*
    Eigen::VectorXd b;        // (m_k) b_k, then b_k - A_k x_{k-1}*, in G's row order
    std::vector<int> sel_col;  // (m_s) the nonzero column of G's first m_s rows, or -1
    std::vector<char> selection;  // per task: its rows are a selection (first in G)
    Eigen::VectorXd c;        // (n_k) Z_k^T x_{k-1}* (k > 0)
    // The unconstrained minimum (SolveUnconstrained):
    Eigen::MatrixXd K;        // (m_k x m_k) A Z (A Z)^T + eps I, when m_k < n_k
    // of K, or of H when m_k >= n_k. Built from an empty matrix, not default-
    // constructed: Eigen 3.4's LLT() leaves its status uninitialised, and
    // moving the Level (std::vector growth in AddLevel) read it (UB, UBSan).
    Eigen::LLT<Eigen::MatrixXd> llt{Eigen::MatrixXd()};
    Eigen::VectorXd t;        // (m_k)
    Eigen::VectorXd y;        // (n_k) y0
    Eigen::VectorXd Cy;       // (rows of the level's problem) C y0
    bool hessian_built = false;  // problem.H filled this tick
    int shortcut_pause = 0;      // ticks left without SolveUnconstrained
    int shortcut_backoff = kShortcutPause;  // the pause after the next failed try
    Eigen::VectorXd x;        // (nv) x_k*
  };

  explicit Impl(Stack* owner) : s(owner) {}

  void StackConstraints(ConstraintMode mode);
  void BuildRelaxableRows();
  void ComputeNullSpace(int k, LevelResult& lr);
  void BuildLevelProblem(int k);
  void BuildHessian(int k);
  bool SolveUnconstrained(int k);
  void MapInfeasibleRows(const QpSolution& sol, int k, std::vector<int>& rows) const;
  RunEnd RunLevels();
  // Solves the relaxation level of relax_stage; on success widens rl, ru.
  // Returns the end.
  RunEnd SolveRelaxation();
  // Whether c's rows are soft at the current relaxation stage.
  bool Soft(const Constraint& c) const {
    return c.active() && c.relaxable() && c.relaxation_stage() == relax_stage;
  }
  void CheckConstraint(const Constraint& c) const;

  Stack* s;
  std::vector<Level> levels;
  // The constraints of the current pass: C (m_in x nv), l, u (m_in), lb, ub (nv).
  Eigen::MatrixXd C;
  Eigen::VectorXd l, u, lb, ub;
  // The variables with a finite lb or ub, ascending (rows of the reduced
  // problems of levels k > 0, after the C rows).
  std::vector<int> bounded;
  // The relaxed rows R (m_r x nv) with (widened) bounds rl, ru (m_r), and
  // the most each may be relaxed by (its constraint's relaxation_limit).
  Eigen::MatrixXd R;
  Eigen::VectorXd rl, ru, rmax, y;
  std::unique_ptr<QpSolver> relax_solver;
  QpProblem relax_problem;
  Eigen::VectorXd x_relax;   // (nv)
  Eigen::VectorXd x_prev;    // (nv) the last level's solution in a pass
  Eigen::VectorXd x_normal;  // (nv) the fallback of the unrelaxed pass
  int relax_stage = 0;       // the relaxation stage being tried (0: none)
};

void Stack::Impl::CheckConstraint(const Constraint& c) const {
  const int nv = s->nv_;
  const Eigen::Index m = c.C().rows();
  const bool ok = (m == 0 || c.C().cols() == nv) && c.l().size() == m && c.u().size() == m &&
                  (c.lb().size() == 0 || c.lb().size() == nv) &&
                  (c.ub().size() == 0 || c.ub().size() == nv);
  if (!ok) {
    throw std::invalid_argument(
        "constraint '" + c.name() + "': expected C (m x " + std::to_string(nv) +
        "), l and u (m), lb and ub (" + std::to_string(nv) + " or empty); got C " +
        std::to_string(m) + " x " + std::to_string(c.C().cols()) + ", l " +
        std::to_string(c.l().size()) + ", u " + std::to_string(c.u().size()) + ", lb " +
        std::to_string(c.lb().size()) + ", ub " + std::to_string(c.ub().size()) +
        "; Update() must fill them");
  }
}

void Stack::Impl::StackConstraints(ConstraintMode mode) {
  const int nv = s->nv_;
  Eigen::Index m = 0;
  for (const auto& c : s->constraints_) {
    if (!c->active() || (mode != ConstraintMode::kAll && Soft(*c))) continue;
    CheckConstraint(*c);
    m += c->C().rows();
  }
  if (mode == ConstraintMode::kHardPlusRelaxed) m += R.rows();
  C.resize(m, nv);
  l.resize(m);
  u.resize(m);
  lb.setConstant(nv, -kInf);
  ub.setConstant(nv, kInf);
  Eigen::Index row = 0;
  for (const auto& c : s->constraints_) {
    if (!c->active() || (mode != ConstraintMode::kAll && Soft(*c))) continue;
    const Eigen::Index mc = c->C().rows();
    if (mc > 0) {
      C.middleRows(row, mc) = c->C();
      l.segment(row, mc) = c->l();
      u.segment(row, mc) = c->u();
      row += mc;
    }
    if (c->lb().size() == nv) lb = lb.cwiseMax(c->lb());
    if (c->ub().size() == nv) ub = ub.cwiseMin(c->ub());
  }
  if (mode == ConstraintMode::kHardPlusRelaxed && R.rows() > 0) {
    C.bottomRows(R.rows()) = R;
    l.tail(R.rows()) = rl;
    u.tail(R.rows()) = ru;
  }
  bounded.clear();
  for (int i = 0; i < nv; ++i) {
    if (std::isfinite(lb(i)) || std::isfinite(ub(i))) bounded.push_back(i);
  }
}

void Stack::Impl::BuildRelaxableRows() {
  const int nv = s->nv_;
  Eigen::Index m = 0;
  for (const auto& c : s->constraints_) {
    if (!Soft(*c)) continue;
    CheckConstraint(*c);
    m += c->C().rows();
    if (HasFiniteEntry(c->lb()) || HasFiniteEntry(c->ub())) m += nv;
  }
  R.setZero(m, nv);
  rl.setConstant(m, -kInf);
  ru.setConstant(m, kInf);
  rmax.resize(m);
  Eigen::Index row = 0;
  for (const auto& c : s->constraints_) {
    if (!Soft(*c)) continue;
    const Eigen::Index first = row;
    const Eigen::Index mc = c->C().rows();
    if (mc > 0) {
      R.middleRows(row, mc) = c->C();
      rl.segment(row, mc) = c->l();
      ru.segment(row, mc) = c->u();
      row += mc;
    }
    if (HasFiniteEntry(c->lb()) || HasFiniteEntry(c->ub())) {
      R.middleRows(row, nv).diagonal().setOnes();
      if (c->lb().size() == nv) rl.segment(row, nv) = c->lb();
      if (c->ub().size() == nv) ru.segment(row, nv) = c->ub();
      row += nv;
    }
    rmax.segment(first, row - first).setConstant(c->relaxation_limit());
  }
}

// Z_k from Z_{k-1} and the rows of level k - 1 projected on it,
// B = A_{k-1} Z_{k-1}: N = null(B) (NullSpaceBasis, threshold
// rank_tolerance * the largest row norm of every level above), Z_k = Z_{k-1} N.
// The dofs level 0's rows do not touch (their columns of A_0 are exactly
// zero, e.g. the arms for the feet contacts) stay unit vectors of Z_1, and
// the products with Z_1 copy them instead of multiplying.
void Stack::Impl::ComputeNullSpace(int k, LevelResult& lr) {
  const int nv = s->nv_;
  Level& lv = levels[k];
  if (k == 0) {
    lv.n = nv;
    lv.row_scale = 0.0;
    lr.equality_rank = 0;
    return;
  }
  const Level& up = levels[k - 1];
  lv.row_scale = up.row_scale;
  for (const TaskRows& rows : up.rows) {
    for (Eigen::Index i = 0; i < rows.A.rows(); ++i) {
      lv.row_scale = std::max(lv.row_scale, rows.A.row(i).norm());
    }
  }
  if (up.n == 0) {
    lv.n = 0;
    lr.equality_rank = nv;
    return;
  }
  lv.null_space.Compute(up.GZ.topRows(up.m), s->options_.rank_tolerance * lv.row_scale);
  const NullSpaceBasis& ns = lv.null_space;
  const int r = ns.rank();
  lv.n = up.n - r;
  lr.equality_rank = nv - lv.n;
  lv.dense = lv.n;
  if (lv.n == 0) return;
  const Eigen::MatrixXd& N = ns.basis();
  if (k == 1) {
    // Z_0 = I: Z_1 = N = [N_d E], E the unit vectors of A_0's zero columns.
    lv.Z = N;
    lv.dense = ns.dense_columns();
    return;
  }
  // Z_k = Z_{k-1} N with Z_{k-1} = [D E]: D N_top + E N_bottom, E's rows
  // scattered.
  lv.Z.resize(nv, lv.n);
  const int d_up = up.dense;
  lv.Z.noalias() = up.Z.leftCols(d_up) * N.topRows(d_up);
  if (k - 1 == 1) {
    const std::vector<int>& unit = levels[k - 1].null_space.zero_columns();
    for (int j = 0; j < static_cast<int>(unit.size()); ++j) {
      lv.Z.row(unit[j]) += N.row(d_up + j);
    }
  }
}

// H = (A Z)^T (A Z) + eps I of level k (the lower and upper triangles), for
// the back-end or the unconstrained minimum; BuildLevelProblem leaves it out
// because the unconstrained minimum seldom needs it. Sets hessian_built.
void Stack::Impl::BuildHessian(int k) {
  Level& lv = levels[k];
  QpProblem& p = lv.problem;
  p.H.setZero();
  if (lv.m > 0) {
    // One triangle (half the products), then mirrored.
    p.H.selfadjointView<Eigen::Lower>().rankUpdate(lv.GZ.topRows(lv.m).transpose());
    for (int c = 1; c < lv.n; ++c) p.H.col(c).head(c) = p.H.row(c).head(c).transpose();
  }
  p.H.diagonal().array() += s->options_.regularisation;
  lv.hessian_built = true;
}

// Level k's problem in y, with x = x_{k-1}* + Z_k y (level 0: y = x):
//   H = (A Z)^T (A Z) + eps I,  g = -(A Z)^T (b - A x_{k-1}*) + eps Z^T x_{k-1}*,
//   rows [C Z; Z_B] with bounds [l - C x*, u - C x*; lb_B - x*_B, ub_B - x*_B]
// (B: the variables with a finite bound), no equalities, no bounds on y.
// A_k and C are multiplied by Z_k together, as G = [A_k; C]. Also leaves
// A_k Z_k in the top rows of lv.GZ, the next level's input. Precondition:
// lv.n > 0 (level 0: lv.n = nv).
void Stack::Impl::BuildLevelProblem(int k) {
  Level& lv = levels[k];
  lv.hessian_built = false;
  const int n = lv.n;
  const int nv = s->nv_;
  const int m_in = static_cast<int>(C.rows());
  int m = 0;
  for (const TaskRows& rows : lv.rows) m += rows.rows();
  lv.m = m;
  const int m_g = k == 0 ? m : m + m_in;
  lv.G.resize(m_g, nv);
  lv.b.resize(m);
  // Row order: the tasks whose rows each have at most one nonzero entry
  // (a postural task: a selection of dofs) first, their products with Z
  // taken as scaled rows of Z; then the other tasks; then C.
  lv.sel_col.clear();
  const int num_tasks = static_cast<int>(lv.rows.size());
  for (int t = 0; t < num_tasks; ++t) {
    lv.selection[t] = lv.rows[t].rows() > 0 && AppendSelectionColumns(lv.rows[t].A, lv.sel_col);
  }
  int row = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (int t = 0; t < num_tasks; ++t) {
      const TaskRows& rows = lv.rows[t];
      const int mt = rows.rows();
      if (mt == 0 || static_cast<bool>(lv.selection[t]) != (pass == 0)) continue;
      lv.G.middleRows(row, mt) = rows.A;
      lv.b.segment(row, mt) = rows.b;
      row += mt;
    }
  }
  const int m_s = static_cast<int>(lv.sel_col.size());
  QpProblem& p = lv.problem;
  const double eps = s->options_.regularisation;
  if (k == 0) {
    lv.GZ.resize(m, n);
    lv.GZ = lv.G;
    p.ResizeForOverwrite(n, 0, m_in);
    if (m > 0) {
      p.g.noalias() = -lv.G.transpose() * lv.b;
    } else {
      p.g.setZero();
    }
    p.C = C;
    p.l = l;
    p.u = u;
    p.lb = lb;
    p.ub = ub;
    return;
  }
  if (m_in > 0) lv.G.bottomRows(m_in) = C;
  lv.GZ.resize(m_g, n);
  lv.Gx.resize(m_g);
  for (int i = 0; i < m_s; ++i) {
    const int c = lv.sel_col[i];
    if (c < 0) {
      lv.GZ.row(i).setZero();
      lv.Gx(i) = 0.0;
    } else {
      lv.GZ.row(i) = lv.G(i, c) * lv.Z.row(c);
      lv.Gx(i) = lv.G(i, c) * x_prev(c);
    }
  }
  const int m_rest = m_g - m_s;
  const auto G_rest = lv.G.bottomRows(m_rest);
  auto GZ_rest = lv.GZ.bottomRows(m_rest);
  GZ_rest.leftCols(lv.dense).noalias() = G_rest * lv.Z.leftCols(lv.dense);
  if (lv.dense < n) {
    const std::vector<int>& unit = lv.null_space.zero_columns();
    for (int j = 0; j < n - lv.dense; ++j) GZ_rest.col(lv.dense + j) = G_rest.col(unit[j]);
  }
  lv.Gx.tail(m_rest).noalias() = G_rest * x_prev;
  lv.b -= lv.Gx.head(m);
  const int m_b = static_cast<int>(bounded.size());
  p.ResizeForOverwrite(n, 0, m_in + m_b);
  p.lb.setConstant(-kInf);
  p.ub.setConstant(kInf);
  if (m > 0) {
    p.g.noalias() = -lv.GZ.topRows(m).transpose() * lv.b;
  } else {
    p.g.setZero();
  }
  lv.c.resize(n);
  lv.c.noalias() = lv.Z.transpose() * x_prev;
  p.g.noalias() += eps * lv.c;
  if (m_in > 0) {
    p.C.topRows(m_in) = lv.GZ.bottomRows(m_in);
    p.l.head(m_in) = l - lv.Gx.tail(m_in);
    p.u.head(m_in) = u - lv.Gx.tail(m_in);
  }
  for (int j = 0; j < m_b; ++j) {
    const int i = bounded[j];
    p.C.row(m_in + j) = lv.Z.row(i);
    p.l(m_in + j) = lb(i) - x_prev(i);
    p.u(m_in + j) = ub(i) - x_prev(i);
  }
}

// Level k's unconstrained minimum y0 = -H^-1 g, and whether it meets every
// row and bound of the level's problem within the back-end's tolerance
// (violation > tolerance * max(1, |bound|), the active-set's rule): then it is
// the level's optimum (the problem is strictly convex) and no back-end runs.
// With H = B^T B + eps I, B = A Z (m_k x n_k) and g = -B^T b + eps c:
//   y0 = B^T (B B^T + eps I)^-1 (b + B c) - c   when m_k < n_k and eps > 0
// (an m_k x m_k Cholesky instead of n_k x n_k), else y0 = -H^-1 g by the
// Cholesky of H. False if the Cholesky fails or y0 is not finite.
bool Stack::Impl::SolveUnconstrained(int k) {
  Level& lv = levels[k];
  const QpProblem& p = lv.problem;
  const int n = lv.n;
  const int m = lv.m;
  const double eps = s->options_.regularisation;
  lv.y.resize(n);
  if (m < n && eps > 0.0) {
    const auto B = lv.GZ.topRows(m);
    lv.K.resize(m, m);
    lv.K.noalias() = B * B.transpose();
    lv.K.diagonal().array() += eps;
    lv.t = lv.b;
    if (k > 0) lv.t.noalias() += B * lv.c;
    lv.llt.compute(lv.K);
    if (lv.llt.info() != Eigen::Success) return false;
    lv.llt.solveInPlace(lv.t);
    lv.y.noalias() = B.transpose() * lv.t;
    if (k > 0) lv.y -= lv.c;
  } else {
    BuildHessian(k);
    lv.llt.compute(p.H);
    if (lv.llt.info() != Eigen::Success) return false;
    lv.y = -p.g;
    lv.llt.solveInPlace(lv.y);
  }
  if (!lv.y.allFinite()) return false;
  const double tol = s->options_.solver.tolerance;
  const int rows = p.num_inequalities();
  lv.Cy.resize(rows);
  if (rows > 0) lv.Cy.noalias() = p.C * lv.y;
  for (int i = 0; i < rows; ++i) {
    if (lv.Cy(i) < p.l(i) - tol * std::max(1.0, std::abs(p.l(i)))) return false;
    if (lv.Cy(i) > p.u(i) + tol * std::max(1.0, std::abs(p.u(i)))) return false;
  }
  for (int i = 0; i < n; ++i) {
    if (lv.y(i) < p.lb(i) - tol * std::max(1.0, std::abs(p.lb(i)))) return false;
    if (lv.y(i) > p.ub(i) + tol * std::max(1.0, std::abs(p.ub(i)))) return false;
  }
  return true;
}

// The back-end's certificate in the level's terms: rows of C as they are,
// the reduced problem's bound rows and the variables' bounds as m_in + i.
void Stack::Impl::MapInfeasibleRows(const QpSolution& sol, int k, std::vector<int>& rows) const {
  const int m_in = static_cast<int>(C.rows());
  rows.clear();
  for (const int r : sol.infeasible_rows) {
    rows.push_back(r < m_in || k == 0 ? r : m_in + bounded[r - m_in]);
  }
  for (const int i : sol.infeasible_bounds) rows.push_back(m_in + i);
  std::sort(rows.begin(), rows.end());
}

RunEnd Stack::Impl::RunLevels() {
  StackResult& result = s->result_;
  for (LevelResult& lr : result.levels) ResetLevelResult(lr);
  for (int k = 0; k < static_cast<int>(levels.size()); ++k) {
    const Clock::time_point t0 = Clock::now();
    Level& lv = levels[k];
    LevelResult& lr = result.levels[k];
    lr.skipped = false;
    ComputeNullSpace(k, lr);
    RunEnd end = RunEnd::kAllSolved;
    if (FindInconsistentBounds(l, u, lb, ub, lr.infeasible_rows)) {
      lr.status = SolverStatus::kInfeasible;
      end = RunEnd::kInfeasible;
    } else if (lv.n == 0) {
      // Fully determined by the levels above.
      lv.x = x_prev;
      lr.status = SolverStatus::kSolved;
    } else {
      BuildLevelProblem(k);
      lv.solver->Reserve(lv.problem.num_variables(), lv.problem.num_equalities(),
                         lv.problem.num_inequalities());
      // After a failed try, the next ticks go straight to the back-end (a
      // level held by its constraints usually stays so; see kShortcutPause);
      // the answer is the same either way, only the work differs.
      bool unconstrained = false;
      if (lv.shortcut_pause > 0) {
        --lv.shortcut_pause;
      } else {
        unconstrained = SolveUnconstrained(k);
        if (unconstrained) {
          lv.shortcut_backoff = kShortcutPause;
        } else {
          lv.shortcut_pause = lv.shortcut_backoff;
          lv.shortcut_backoff = std::min(2 * lv.shortcut_backoff, kMaxShortcutPause);
        }
      }
      if (!unconstrained && !lv.hessian_built) BuildHessian(k);
      const QpSolution* sol = unconstrained ? nullptr : &lv.solver->Solve(lv.problem);
      lr.status = unconstrained ? SolverStatus::kSolved : sol->status;
      lr.iterations = unconstrained ? 0 : sol->iterations;
      const Eigen::VectorXd& y = unconstrained ? lv.y : sol->x;
      const bool finite = y.size() == lv.n && y.allFinite();
      const bool usable = finite && (lr.status == SolverStatus::kSolved ||
                                     lr.status == SolverStatus::kMaxIterations);
      if (usable) {
        if (s->level_observer_) {
          if (!lv.hessian_built) BuildHessian(k);
          s->level_observer_(k, lv.problem, y);
        }
        if (k == 0) {
          lv.x = y;
        } else {
          lv.x = x_prev;
          lv.x.noalias() += lv.Z * y;
        }
        if (lr.status == SolverStatus::kMaxIterations) end = RunEnd::kMaxIter;
      } else if (lr.status == SolverStatus::kInfeasible) {
        MapInfeasibleRows(*sol, k, lr.infeasible_rows);
        end = RunEnd::kInfeasible;
      } else {
        if (lr.status == SolverStatus::kSolved) lr.status = SolverStatus::kNumericalError;
        end = RunEnd::kError;
      }
    }
    if (end == RunEnd::kAllSolved || end == RunEnd::kMaxIter) {
      x_prev = lv.x;
      lr.x = lv.x;
    }
    lr.time_us = MicrosecondsSince(t0);
    if (end != RunEnd::kAllSolved) return end;
  }
  return RunEnd::kAllSolved;
}

RunEnd Stack::Impl::SolveRelaxation() {
  const Clock::time_point t0 = Clock::now();
  const int nv = s->nv_;
  LevelResult& lr = s->result_.relaxation;
  ResetLevelResult(lr);
  lr.skipped = false;
  BuildRelaxableRows();
  StackConstraints(ConstraintMode::kHardOnly);
  const int m_r = static_cast<int>(R.rows());
  const int m_h = static_cast<int>(C.rows());
  QpProblem& p = relax_problem;
  p.Resize(nv + m_r, 0, m_h + m_r);
  p.H.diagonal().head(nv).setConstant(s->options_.regularisation);
  p.H.diagonal().tail(m_r).setOnes();
  p.C.topLeftCorner(m_h, nv) = C;
  p.l.head(m_h) = l;
  p.u.head(m_h) = u;
  p.C.bottomLeftCorner(m_r, nv) = R;
  p.C.bottomRightCorner(m_r, m_r).diagonal().setConstant(-1.0);
  p.l.tail(m_r) = rl;
  p.u.tail(m_r) = ru;
  p.lb.head(nv) = lb;
  p.ub.head(nv) = ub;
  p.lb.tail(m_r) = -rmax;
  p.ub.tail(m_r) = rmax;
  RunEnd end = RunEnd::kAllSolved;
  if (FindInconsistentBounds(p, lr.infeasible_rows)) {
    lr.status = SolverStatus::kInfeasible;
    end = RunEnd::kInfeasible;
  } else {
    const QpSolution& sol = relax_solver->Solve(p);
    lr.status = sol.status;
    lr.iterations = sol.iterations;
    const bool finite = sol.x.size() == nv + m_r && sol.x.allFinite();
    if (sol.status == SolverStatus::kSolved && finite) {
      lr.x = sol.x;
      x_relax = sol.x.head(nv);
      y.noalias() = R * x_relax;
      const double tol = s->options_.solver.tolerance;
      for (int i = 0; i < m_r; ++i) {
        const double margin = 10.0 * tol * std::max(1.0, std::abs(y(i)));
        if (y(i) < rl(i)) rl(i) = y(i) - margin;
        if (y(i) > ru(i)) ru(i) = y(i) + margin;
      }
    } else if (sol.status == SolverStatus::kInfeasible) {
      lr.infeasible_rows.assign(sol.infeasible_rows.begin(), sol.infeasible_rows.end());
      end = RunEnd::kInfeasible;
    } else if (sol.status == SolverStatus::kMaxIterations) {
      end = RunEnd::kMaxIter;
    } else {
      if (lr.status == SolverStatus::kSolved) lr.status = SolverStatus::kNumericalError;
      end = RunEnd::kError;
    }
  }
  lr.time_us = MicrosecondsSince(t0);
  return end;
}

Stack::Stack(StackOptions options, int nv)
    : options_(std::move(options)), nv_(nv), impl_(std::make_unique<Impl>(this)) {
  if (nv_ <= 0) throw std::invalid_argument("Stack: nv must be > 0, got " + std::to_string(nv_));
  if (!(options_.regularisation >= 0.0)) {
    throw std::invalid_argument("Stack: regularisation must be >= 0, got " +
                                std::to_string(options_.regularisation));
  }
  if (!(options_.rank_tolerance > 0.0)) {
    throw std::invalid_argument("Stack: rank_tolerance must be > 0, got " +
                                std::to_string(options_.rank_tolerance));
  }
  result_.x = Eigen::VectorXd::Zero(nv_);
  impl_->x_prev = Eigen::VectorXd::Zero(nv_);
  impl_->x_normal = Eigen::VectorXd::Zero(nv_);
  impl_->x_relax = Eigen::VectorXd::Zero(nv_);
}

Stack::~Stack() = default;

void Stack::AddLevel(std::vector<std::unique_ptr<Task>> tasks) {
  if (tasks.empty()) {
    throw std::invalid_argument("Stack::AddLevel: level " + std::to_string(levels_.size()) +
                                " has no tasks; give every level at least one task");
  }
  for (const auto& t : tasks) {
    if (!t) throw std::invalid_argument("Stack::AddLevel: a task is null");
  }
  Impl::Level lv;
  lv.solver = MakeQpSolver(options_.solver);
  lv.rows.resize(tasks.size());
  lv.dofs.resize(tasks.size());
  lv.mapped.assign(tasks.size(), 0);
  lv.selection.assign(tasks.size(), 0);
  lv.x = Eigen::VectorXd::Zero(nv_);
  impl_->levels.push_back(std::move(lv));
  levels_.push_back(std::move(tasks));
  LevelResult lr;
  lr.x = Eigen::VectorXd::Zero(nv_);
  result_.levels.push_back(std::move(lr));
}

void Stack::AddConstraint(std::unique_ptr<Constraint> constraint) {
  if (!constraint) throw std::invalid_argument("Stack::AddConstraint: the constraint is null");
  if (constraint->relaxable() && !impl_->relax_solver) {
    impl_->relax_solver = MakeQpSolver(options_.solver);
  }
  constraints_.push_back(std::move(constraint));
}

int Stack::num_levels() const { return static_cast<int>(levels_.size()); }

Task* Stack::FindTask(const std::string& name) {
  for (auto& level : levels_) {
    for (auto& t : level) {
      if (t->name() == name) return t.get();
    }
  }
  return nullptr;
}

Constraint* Stack::FindConstraint(const std::string& name) {
  for (auto& c : constraints_) {
    if (c->name() == name) return c.get();
  }
  return nullptr;
}

const StackResult& Stack::Solve(const model::RobotModel& robot, const ControlContext& context) {
  const Clock::time_point t0 = Clock::now();
  for (int k = 0; k < num_levels(); ++k) {
    Impl::Level& lv = impl_->levels[k];
    for (int t = 0; t < static_cast<int>(levels_[k].size()); ++t) {
      Task& task = *levels_[k][t];
      // Inactive tasks are updated too (they contribute no rows): a task may
      // need to see its deactivation, e.g. ContactTask re-captures its
      // reference when it is switched on again.
      task.Update(robot, context);
      MapJointsToDofs(task.config().disabled_joints, robot, lv.dofs[t]);
      lv.mapped[t] = 1;
    }
  }
  for (auto& c : constraints_) {
    if (c->active()) c->Update(robot, context);
  }
  SolveUpdated(robot.v(), context);
  result_.time_us = MicrosecondsSince(t0);
  return result_;
}

const StackResult& Stack::SolveUpdated(const Eigen::Ref<const Eigen::VectorXd>& v,
                                       const ControlContext& context) {
  const Clock::time_point t0 = Clock::now();
  Impl& im = *impl_;
  // Rows of every task, the same for every pass.
  for (int k = 0; k < num_levels(); ++k) {
    Impl::Level& lv = im.levels[k];
    for (int t = 0; t < static_cast<int>(levels_[k].size()); ++t) {
      const Task& task = *levels_[k][t];
      if (task.config().active && !task.config().disabled_joints.empty()) {
        if (!lv.mapped[t] || lv.dofs[t].size() != task.config().disabled_joints.size()) {
          throw std::logic_error("task '" + task.name() +
                                 "' has disabled_joints that were never mapped to dofs; "
                                 "call Stack::Solve(robot, context) instead of SolveUpdated");
        }
      }
      BuildTaskRows(task, lv.dofs[t], v, context, lv.rows[t]);
      if (lv.rows[t].rows() > 0 && lv.rows[t].A.cols() != nv_) {
        throw std::invalid_argument("task '" + task.name() + "': jacobian has " +
                                    std::to_string(lv.rows[t].A.cols()) +
                                    " columns, the stack has nv = " + std::to_string(nv_));
      }
    }
  }

  result_.relaxed_constraints.clear();
  result_.relaxation_tried = false;
  result_.infeasible_level = -1;
  result_.infeasible_rows.clear();
  ResetLevelResult(result_.relaxation);
  result_.relaxation.skipped = true;

  im.StackConstraints(ConstraintMode::kAll);
  im.x_prev.setZero();
  RunEnd end = im.RunLevels();
  StackStatus status = ToStackStatus(end, StackStatus::kSolved);

  if (end == RunEnd::kInfeasible) {
    int last_stage = 0;
    for (const auto& c : constraints_) {
      if (c->active()) last_stage = std::max(last_stage, c->relaxation_stage());
    }
    if (last_stage > 0) {
      im.x_normal = im.x_prev;
      result_.relaxation_tried = true;
      for (int k = 0; k < num_levels(); ++k) {
        if (result_.levels[k].status != SolverStatus::kInfeasible) continue;
        result_.infeasible_level = k;
        result_.infeasible_rows = result_.levels[k].infeasible_rows;
        break;
      }
      // Stage by stage, until a relaxation is feasible.
      RunEnd relax_end = RunEnd::kInfeasible;
      for (int stage = 1; stage <= last_stage && relax_end == RunEnd::kInfeasible; ++stage) {
        bool any = false;
        for (const auto& c : constraints_) any |= c->active() && c->relaxation_stage() == stage;
        if (!any) continue;
        im.relax_stage = stage;
        relax_end = im.SolveRelaxation();
      }
      for (const auto& c : constraints_) {
        if (im.Soft(*c)) result_.relaxed_constraints.push_back(c->name());
      }
      if (relax_end == RunEnd::kAllSolved) {
        im.StackConstraints(ConstraintMode::kHardPlusRelaxed);
        im.x_prev = im.x_relax;
        end = im.RunLevels();
        status = ToStackStatus(end, StackStatus::kRelaxed);
      } else {
        // The relaxation itself failed: keep the unrelaxed pass's fallback.
        im.x_prev = im.x_normal;
        status = relax_end == RunEnd::kError ? StackStatus::kError : StackStatus::kInfeasible;
      }
      im.relax_stage = 0;
    }
  }

  result_.x = im.x_prev;
  result_.status = status;
  for (int k = 0; k < num_levels(); ++k) {
    double residual = 0.0;
    for (const TaskRows& rows : im.levels[k].rows) residual += rows.Residual(result_.x);
    result_.levels[k].residual = residual;
  }
  result_.time_us = MicrosecondsSince(t0);
  return result_;
}

}  // namespace wbc::controllers
