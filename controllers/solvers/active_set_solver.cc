#include "controllers/solvers/active_set_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

namespace wbc::controllers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// row_side_ / bound_side_ value of a constraint left out as degenerate.
constexpr int kLeftOut = 2;

// A Givens rotation (c, s) with [c s; -s c] [a; b] = [h; 0], h = |(a, b)|.
struct Givens {
  double c = 1.0, s = 0.0, h = 0.0;
};
Givens MakeGivens(double a, double b) {
  Givens g;
  // Plain sqrt: hypot's overflow guard costs more than the whole rotation,
  // and the entries here are far from 1e150.
  g.h = std::sqrt(a * a + b * b);
  if (g.h > 0.0) {
    g.c = a / g.h;
    g.s = b / g.h;
  }
  return g;
}

// Columns (i, j) of M <- (c M_i + s M_j, -s M_i + c M_j).
void RotateColumns(Eigen::MatrixXd* m, int i, int j, const Givens& g) {
  double* a = m->col(i).data();
  double* b = m->col(j).data();
  const int rows = static_cast<int>(m->rows());
  for (int k = 0; k < rows; ++k) {
    const double t1 = a[k];
    const double t2 = b[k];
    a[k] = g.c * t1 + g.s * t2;
    b[k] = -g.s * t1 + g.c * t2;
  }
}

}  // namespace

ActiveSetSolver::ActiveSetSolver(const SolverOptions& options,
                                 const ActiveSetConfig& config)
    : options_(options), config_(config) {
  if (options.max_iterations <= 0) {
    throw std::invalid_argument(
        "active-set: max_iterations must be > 0, got " +
        std::to_string(options.max_iterations));
  }
  if (!(options.tolerance > 0.0)) {
    throw std::invalid_argument("active-set: tolerance must be > 0, got " +
                                std::to_string(options.tolerance));
  }
  if (!(config.dependency_tolerance > 0.0 &&
        config.dependency_tolerance < 1.0) ||
      !(config.degenerate_tolerance >= 0.0) ||
      !(config.min_pivot_ratio > 0.0 && config.min_pivot_ratio < 1.0) ||
      !(config.regularisation > 0.0)) {
    throw std::invalid_argument(
        "active-set: dependency_tolerance and min_pivot_ratio must be in "
        "(0, 1), degenerate_tolerance >= 0 and regularisation > 0");
  }
}

void ActiveSetSolver::Resize(int n, int m_eq, int m_in) {
  if (n == n_ && m_eq == m_eq_ && m_in == m_in_) return;
  n_ = n;
  m_eq_ = m_eq;
  m_in_ = m_in;
  L_.setZero(n, n);
  J_.setZero(n, n);
  R_.setZero(n, n);
  At_.setZero(n, m_eq);
  Ct_.setZero(n, m_in);
  c_norm_.setZero(m_in);
  x_.setZero(n);
  x0_.setZero(n);
  cx_.setZero(m_in);
  d_.setZero(n);
  z_.setZero(n);
  r_.setZero(n);
  w_.setZero(n);
  u_.setZero(n);
  hx_.setZero(n);
  active_id_.assign(n, -1);
  active_side_.assign(n, 0);
  coupled_.clear();
  coupled_.reserve(n);
  isolated_.clear();
  isolated_.reserve(n);
  row_side_.assign(m_in, 0);
  bound_side_.assign(n, 0);
  dependent_eq_.clear();
  dependent_eq_.reserve(m_eq);
  warm_id_.clear();
  warm_id_.reserve(n);
  warm_side_.clear();
  warm_side_.reserve(n);
  left_out_id_.clear();
  left_out_id_.reserve(n + m_in);
  left_out_side_.clear();
  left_out_side_.reserve(n + m_in);
  warm_valid_ = false;
  solution_.x.setZero(n);
  solution_.infeasible_rows.clear();
  solution_.infeasible_rows.reserve(m_in);
  solution_.infeasible_bounds.clear();
  solution_.infeasible_bounds.reserve(n);
  solution_.infeasible_equalities.clear();
  solution_.infeasible_equalities.reserve(m_eq);
  multipliers_.lambda_eq.setZero(m_eq);
  multipliers_.lambda_in.setZero(m_in);
  multipliers_.z_lower.setZero(n);
  multipliers_.z_upper.setZero(n);
}

// L L^T = H + delta I (lower triangle of H), then J = L^-T and
// x0 = -J J^T g. Returns false if no delta in the schedule works.
// A variable that H couples to no other (every off-diagonal entry of its
// row is zero: a dof no task row of the level touches, with only the
// regularisation on its diagonal) is factored on its own, L_jj =
// sqrt(H_jj + delta), J_jj = 1 / L_jj; the coupled ones (nc) are gathered
// into L_'s top-left corner and factored densely, nc^3 / 3 flops instead of
// n^3 / 3. J is then L^-T up to a permutation: still J^T (H + delta I) J = I,
// all the method needs.
bool ActiveSetSolver::Factorize(const QpProblem& p) {
  const int n = n_;
  double max_diag = 1.0;
  for (int i = 0; i < n; ++i) {
    max_diag = std::max(max_diag, std::abs(p.H(i, i)));
  }
  coupled_.clear();
  isolated_.clear();
  for (int j = 0; j < n; ++j) {
    bool alone = true;
    for (int i = 0; i < j && alone; ++i) alone = p.H(j, i) == 0.0;
    for (int i = j + 1; i < n && alone; ++i) alone = p.H(i, j) == 0.0;
    (alone ? isolated_ : coupled_).push_back(j);
  }
  const int nc = static_cast<int>(coupled_.size());
  auto Lc = L_.topLeftCorner(nc, nc);
  const double min_pivot = config_.min_pivot_ratio * max_diag;
  regularisation_ = 0.0;
  bool ok = false;
  for (int attempt = 0; attempt <= 9 && !ok; ++attempt) {
    for (int b = 0; b < nc; ++b) {
      for (int a = b; a < nc; ++a) Lc(a, b) = p.H(coupled_[a], coupled_[b]);
    }
    Lc.diagonal().array() += regularisation_;
    // Eigen's in-place LLT on the preallocated L_ (no allocation); it
    // returns the index of a non-positive pivot, or -1.
    ok = Eigen::internal::llt_inplace<double, Eigen::Lower>::unblocked(Lc) < 0;
    // An ill-conditioned H passes the LLT with tiny pivots: regularise too.
    double min_diag = nc > 0 ? Lc.diagonal().minCoeff() : kInf;
    for (const int j : isolated_) {
      const double h = p.H(j, j) + regularisation_;
      min_diag = std::min(min_diag, h > 0.0 ? std::sqrt(h) : 0.0);
    }
    if (ok) ok = min_diag > std::sqrt(min_pivot);
    if (ok) ok = nc == 0 || Lc.diagonal().allFinite();
    if (!ok) {
      regularisation_ = regularisation_ == 0.0
                            ? config_.regularisation * max_diag
                            : 100.0 * regularisation_;
    }
  }
  if (!ok) return false;
  // J = L^-T on the coupled block: column a of Lc^-1 by forward substitution
  // with contiguous column updates (nc^3 / 6 flops), scattered as row
  // coupled_[a] of J.
  J_.setZero();
  for (const int j : isolated_) J_(j, j) = 1.0 / std::sqrt(p.H(j, j) + regularisation_);
  for (int a = 0; a < nc; ++a) {
    auto x = w_.head(nc);
    x.setZero();
    x(a) = 1.0;
    for (int k = a; k < nc; ++k) {
      x(k) /= Lc(k, k);
      if (k + 1 < nc) x.tail(nc - k - 1) -= x(k) * Lc.col(k).tail(nc - k - 1);
    }
    for (int k = a; k < nc; ++k) J_(coupled_[a], coupled_[k]) = x(k);
  }
  d_.noalias() = J_.transpose() * p.g;
  x0_.noalias() = -J_ * d_;
  return true;
}

double ActiveSetSolver::NormalDot(int id, int side,
                                  const Eigen::VectorXd& v) const {
  if (id < m_eq_) return At_.col(id).dot(v);
  if (id < m_eq_ + m_in_) return side * Ct_.col(id - m_eq_).dot(v);
  return side * v(id - m_eq_ - m_in_);
}

double ActiveSetSolver::Rhs(const QpProblem& p, int id, int side) const {
  if (id < m_eq_) return p.b_eq(id);
  if (id < m_eq_ + m_in_) {
    const int i = id - m_eq_;
    return side > 0 ? p.l(i) : -p.u(i);
  }
  const int i = id - m_eq_ - m_in_;
  return side > 0 ? p.lb(i) : -p.ub(i);
}

// d = J^T n for constraint (id, side).
void ActiveSetSolver::ComputeD(int id, int side) {
  if (id < m_eq_) {
    d_.noalias() = J_.transpose() * At_.col(id);
  } else if (id < m_eq_ + m_in_) {
    d_.noalias() = J_.transpose() * Ct_.col(id - m_eq_);
    if (side < 0) d_ = -d_;
  } else {
    const int i = id - m_eq_ - m_in_;
    for (int k = 0; k < n_; ++k) d_(k) = side * J_(i, k);
  }
}

// z = J2 d2, r = R^-1 d1 from d (the current q).
void ActiveSetSolver::ComputeStep() {
  const int q = q_;
  if (q < n_) {
    z_.noalias() = J_.rightCols(n_ - q) * d_.tail(n_ - q);
  } else {
    z_.setZero();
  }
  // R r = d1 by columns (contiguous).
  r_.head(q) = d_.head(q);
  for (int i = q - 1; i >= 0; --i) {
    r_(i) /= R_(i, i);
    if (i > 0) r_.head(i).noalias() -= r_(i) * R_.col(i).head(i);
  }
}

// Reflects d = J^T n (already computed) so that only its first q + 1
// entries are nonzero, with one Householder reflection P of d2 applied to the
// columns q.. of J (J2 <- J2 P keeps them an orthonormal basis, in the metric
// of H, of the null space of the active normals); then appends the
// constraint with the given multiplier, unless |d2| is within the
// dependency tolerance (returns false; J is unchanged).
bool ActiveSetSolver::AddToFactor(int id, int side, double multiplier) {
  const int q = q_;
  const int m = n_ - q;
  if (m <= 0) return false;
  const double d2_norm = d_.tail(m).norm();
  if (!(d2_norm > config_.dependency_tolerance * d_.norm())) return false;
  if (m > 1) {
    // v = d2 - alpha e1, alpha = -sign(d2_0) |d2| (no cancellation);
    // P = I - v v^T / (alpha (alpha - d2_0)), P d2 = alpha e1.
    const double alpha = d_(q) > 0.0 ? -d2_norm : d2_norm;
    auto v = d_.tail(m);
    const double beta = 1.0 / (alpha * (alpha - v(0)));
    v(0) -= alpha;
    auto J2 = J_.rightCols(m);
    auto w = w_.head(n_);
    w.noalias() = J2 * v;
    w *= beta;
    J2.noalias() -= w * v.transpose();
    v.setZero();
    d_(q) = alpha;
  }
  for (int i = 0; i <= q; ++i) R_(i, q) = d_(i);
  active_id_[q] = id;
  active_side_[q] = side;
  u_(q) = multiplier;
  ++q_;
  SetActiveSide(id, side);
  return true;
}

// Removes the active constraint at `position` (>= q_eq_): shifts the
// columns of R left and restores its triangle with rotations of rows (i,
// i + 1), applied to the columns of J.
void ActiveSetSolver::DropFromFactor(int position) {
  const int q = q_;
  SetActiveSide(active_id_[position], 0);
  for (int c = position; c < q - 1; ++c) {
    for (int i = 0; i <= c + 1; ++i) R_(i, c) = R_(i, c + 1);
    active_id_[c] = active_id_[c + 1];
    active_side_[c] = active_side_[c + 1];
    u_(c) = u_(c + 1);
  }
  for (int i = 0; i < q; ++i) R_(i, q - 1) = 0.0;
  for (int i = position; i < q - 1; ++i) {
    const Givens g = MakeGivens(R_(i, i), R_(i + 1, i));
    R_(i, i) = g.h;
    R_(i + 1, i) = 0.0;
    for (int c = i + 1; c < q - 1; ++c) {
      const double t1 = R_(i, c);
      const double t2 = R_(i + 1, c);
      R_(i, c) = g.c * t1 + g.s * t2;
      R_(i + 1, c) = -g.s * t1 + g.c * t2;
    }
    RotateColumns(&J_, i, i + 1, g);
  }
  active_id_[q - 1] = -1;
  active_side_[q - 1] = 0;
  --q_;
}

// x and u for the current active set from the factors:
//   x = x0 + J1 R^-T (b_A - N^T x0),  u = R^-1 R^-T (b_A - N^T x0).
void ActiveSetSolver::ComputeActiveMinimum(const QpProblem& p) {
  const int q = q_;
  for (int j = 0; j < q; ++j) {
    w_(j) = Rhs(p, active_id_[j], active_side_[j]) -
            NormalDot(active_id_[j], active_side_[j], x0_);
  }
  // R^T v = w (forward), v in w.
  for (int i = 0; i < q; ++i) {
    double v = w_(i);
    for (int k = 0; k < i; ++k) v -= R_(k, i) * w_(k);
    w_(i) = v / R_(i, i);
  }
  x_ = x0_;
  if (q > 0) x_.noalias() += J_.leftCols(q) * w_.head(q);
  for (int i = q - 1; i >= 0; --i) {
    double v = w_(i);
    for (int k = i + 1; k < q; ++k) v -= R_(i, k) * u_(k);
    u_(i) = v / R_(i, i);
  }
}

// One step of iterative refinement of (x, u) for the current active set,
// against the residuals of the factored problem (H + delta I):
//   e = b_A - N^T x,  rho = N u - (H + delta I) x - g,
//   dx = J2 J2^T rho + J1 R^-T e,  du = R^-1 (R^-T e - J1^T rho),
// the exact Newton step of that KKT system. (Against H itself the step would
// not converge along the null space of a singular H.) Needed because x = x0 + ... cancels when H is nearly
// singular (|x0| ~ |g| / lambda_min(H)); one step restores N^T x = b_A to
// rounding.
void ActiveSetSolver::Refine(const QpProblem& p) {
  const int q = q_;
  const int n = n_;
  hx_.noalias() = p.H.selfadjointView<Eigen::Lower>() * x_;
  z_.noalias() = -hx_ - p.g - regularisation_ * x_;  // rho
  for (int j = 0; j < q; ++j) {
    const int id = active_id_[j];
    const int side = active_side_[j];
    w_(j) = Rhs(p, id, side) - NormalDot(id, side, x_);
    if (id < m_eq_) {
      z_.noalias() += u_(j) * At_.col(id);
    } else if (id < m_eq_ + m_in_) {
      z_.noalias() += (side * u_(j)) * Ct_.col(id - m_eq_);
    } else {
      z_(id - m_eq_ - m_in_) += side * u_(j);
    }
  }
  // w <- R^-T e (forward substitution).
  for (int i = 0; i < q; ++i) {
    double v = w_(i);
    for (int k = 0; k < i; ++k) v -= R_(k, i) * w_(k);
    w_(i) = v / R_(i, i);
  }
  // d <- J^T rho: d1 = J1^T rho, d2 = J2^T rho.
  d_.noalias() = J_.transpose() * z_;
  if (q < n) x_.noalias() += J_.rightCols(n - q) * d_.tail(n - q);
  if (q > 0) {
    x_.noalias() += J_.leftCols(q) * w_.head(q);
    // r <- R^-1 (w - d1) (back substitution); u += r.
    for (int i = q - 1; i >= 0; --i) {
      double v = w_(i) - d_(i);
      for (int k = i + 1; k < q; ++k) v -= R_(i, k) * r_(k);
      r_(i) = v / R_(i, i);
    }
    u_.head(q) += r_.head(q);
  }
}

void ActiveSetSolver::SetActiveSide(int id, int side) {
  if (id < m_eq_) return;
  if (id < m_eq_ + m_in_) {
    row_side_[id - m_eq_] = side;
  } else {
    bound_side_[id - m_eq_ - m_in_] = side;
  }
}

// Reports constraint `id` and the active constraints in the combination
// r (computed for id): equalities with |r_j| > threshold, inequalities with
// -r_j > threshold.
void ActiveSetSolver::ReportCertificate(int id, double threshold) {
  auto report = [&](int cid) {
    if (cid < m_eq_) {
      solution_.infeasible_equalities.push_back(cid);
    } else if (cid < m_eq_ + m_in_) {
      solution_.infeasible_rows.push_back(cid - m_eq_);
    } else {
      solution_.infeasible_bounds.push_back(cid - m_eq_ - m_in_);
    }
  };
  report(id);
  for (int j = 0; j < q_; ++j) {
    const bool involved =
        j < q_eq_ ? std::abs(r_(j)) > threshold : -r_(j) > threshold;
    if (involved) report(active_id_[j]);
  }
  std::sort(solution_.infeasible_rows.begin(), solution_.infeasible_rows.end());
  std::sort(solution_.infeasible_bounds.begin(),
            solution_.infeasible_bounds.end());
  std::sort(solution_.infeasible_equalities.begin(),
            solution_.infeasible_equalities.end());
}

// GI: H x + g = N u. Ipopt's: H x + g + A^T lambda - z_l + z_u = 0.
void ActiveSetSolver::FillMultipliers() {
  multipliers_.lambda_eq.setZero();
  multipliers_.lambda_in.setZero();
  multipliers_.z_lower.setZero();
  multipliers_.z_upper.setZero();
  for (int j = 0; j < q_; ++j) {
    const int id = active_id_[j];
    const int side = active_side_[j];
    if (id < m_eq_) {
      multipliers_.lambda_eq(id) = -u_(j);
    } else if (id < m_eq_ + m_in_) {
      multipliers_.lambda_in(id - m_eq_) = -side * u_(j);
    } else if (side > 0) {
      multipliers_.z_lower(id - m_eq_ - m_in_) = u_(j);
    } else {
      multipliers_.z_upper(id - m_eq_ - m_in_) = u_(j);
    }
  }
}

void ActiveSetSolver::Finish(const QpProblem& p, SolverStatus status) {
  solution_.status = status;
  if (status != SolverStatus::kNumericalError && !x_.allFinite()) {
    solution_.status = SolverStatus::kNumericalError;
  }
  if (solution_.status == SolverStatus::kNumericalError) {
    x_.setZero();
    q_ = 0;
    q_eq_ = 0;
    warm_valid_ = false;
  }
  solution_.x = x_;
  hx_.noalias() = p.H.selfadjointView<Eigen::Lower>() * x_;
  solution_.objective = 0.5 * x_.dot(hx_) + p.g.dot(x_);
  FillMultipliers();
  if (solution_.status == SolverStatus::kSolved ||
      solution_.status == SolverStatus::kMaxIterations) {
    warm_id_.clear();
    warm_side_.clear();
    for (int j = q_eq_; j < q_; ++j) {
      warm_id_.push_back(active_id_[j]);
      warm_side_.push_back(active_side_[j]);
    }
    warm_valid_ = true;
  } else {
    warm_valid_ = false;
  }
}

const QpSolution& ActiveSetSolver::Solve(const QpProblem& p) {
  p.CheckSizes("ActiveSetSolver::Solve");
  const bool same_sizes = p.num_variables() == n_ && p.num_equalities() == m_eq_ &&
                          p.num_inequalities() == m_in_;
  Resize(p.num_variables(), p.num_equalities(), p.num_inequalities());
  ClearActiveSet();
  if (ReportContradictoryBounds(p)) {
    Finish(p, SolverStatus::kInfeasible);
    return solution_;
  }
  if (!Factorize(p)) {
    Finish(p, SolverStatus::kNumericalError);
    return solution_;
  }
  StoreNormals(p);
  StartActiveSet(p, options_.warm_start && same_sizes && warm_valid_);

  // The dual loop: add the most violated constraint until none is. When
  // none is, x and u are refined once and the constraints checked again.
  bool refined = false;
  for (;;) {
    const Violation v = MostViolated(p);
    if (v.id < 0) {
      if (!refined) {
        Refine(p);
        refined = true;
        continue;
      }
      int side = 0;
      const int id = FirstUnsatisfiedSetAside(p, &side);
      if (id >= 0) {
        ComputeD(id, side);
        ComputeStep();
        FinishInfeasible(p, id);
      } else {
        Finish(p, SolverStatus::kSolved);
      }
      return solution_;
    }
    refined = false;
    switch (StepUntilActive(p, v.id, v.side)) {
      case StepResult::kActive:
      case StepResult::kLeftOut:
        break;
      case StepResult::kInfeasible:
        FinishInfeasible(p, v.id);
        return solution_;
      case StepResult::kMaxIterations:
        Finish(p, SolverStatus::kMaxIterations);
        return solution_;
      case StepResult::kNumericalError:
        Finish(p, SolverStatus::kNumericalError);
        return solution_;
    }
  }
}

void ActiveSetSolver::ClearActiveSet() {
  last_warm_ = false;
  solution_.iterations = 0;
  solution_.infeasible_rows.clear();
  solution_.infeasible_bounds.clear();
  solution_.infeasible_equalities.clear();
  q_ = 0;
  q_eq_ = 0;
  std::fill(row_side_.begin(), row_side_.end(), 0);
  std::fill(bound_side_.begin(), bound_side_.end(), 0);
  dependent_eq_.clear();
  left_out_id_.clear();
  left_out_side_.clear();
  x_.setZero();
}

bool ActiveSetSolver::ReportContradictoryBounds(const QpProblem& p) {
  const double tol = options_.tolerance;
  for (int i = 0; i < m_in_; ++i) {
    if (p.l(i) > p.u(i) + tol * std::max(1.0, std::abs(p.u(i)))) {
      solution_.infeasible_rows.push_back(i);
    }
  }
  for (int i = 0; i < n_; ++i) {
    if (p.lb(i) > p.ub(i) + tol * std::max(1.0, std::abs(p.ub(i)))) {
      solution_.infeasible_bounds.push_back(i);
    }
  }
  return !solution_.infeasible_rows.empty() || !solution_.infeasible_bounds.empty();
}

void ActiveSetSolver::StoreNormals(const QpProblem& p) {
  if (m_eq_ > 0) At_.noalias() = p.A_eq.transpose();
  if (m_in_ > 0) {
    Ct_.noalias() = p.C.transpose();
    for (int i = 0; i < m_in_; ++i) c_norm_(i) = Ct_.col(i).norm();
  }
}

// The equalities first (dependent ones are checked at the end), then, warm,
// the previous active inequalities, dropping those with a negative
// multiplier; x is the minimum on the resulting active set.
void ActiveSetSolver::StartActiveSet(const QpProblem& p, bool warm) {
  for (int i = 0; i < m_eq_; ++i) {
    ComputeD(i, 1);
    if (!AddToFactor(i, 1, 0.0)) dependent_eq_.push_back(i);
  }
  q_eq_ = q_;
  if (!warm) {
    ComputeActiveMinimum(p);
    Refine(p);
    return;
  }
  for (std::size_t k = 0; k < warm_id_.size(); ++k) {
    const int id = warm_id_[k];
    const int side = warm_side_[k];
    if (!std::isfinite(Rhs(p, id, side))) continue;
    ComputeD(id, side);
    AddToFactor(id, side, 0.0);
  }
  last_warm_ = q_ > q_eq_;
  ComputeActiveMinimum(p);
  Refine(p);
  const double tol = options_.tolerance;
  while (q_ > q_eq_) {
    double u_max = 0.0;
    int worst = -1;
    for (int j = q_eq_; j < q_; ++j) {
      u_max = std::max(u_max, std::abs(u_(j)));
      if (worst < 0 || u_(j) < u_(worst)) worst = j;
    }
    if (u_(worst) >= -tol * std::max(1.0, u_max)) break;
    DropFromFactor(worst);
    ++solution_.iterations;
    ComputeActiveMinimum(p);
    Refine(p);
  }
  for (int j = q_eq_; j < q_; ++j) u_(j) = std::max(u_(j), 0.0);
}

// Violations beyond the tolerance (relative to the bound), rows' scaled by
// |n|; the worst of the constraints not active.
ActiveSetSolver::Violation ActiveSetSolver::MostViolated(const QpProblem& p) {
  Violation worst;
  auto consider = [&](double slack, double bound, double scale, int id, int side) {
    if (slack < -options_.tolerance * std::max(1.0, std::abs(bound)) &&
        slack / scale < worst.scaled_slack) {
      worst = {id, side, slack / scale};
    }
  };
  if (m_in_ > 0) cx_.noalias() = p.C * x_;
  for (int i = 0; i < m_in_; ++i) {
    if (row_side_[i] != 0) continue;
    const double scale = c_norm_(i) > 0.0 ? c_norm_(i) : 1.0;
    consider(cx_(i) - p.l(i), p.l(i), scale, m_eq_ + i, 1);
    consider(p.u(i) - cx_(i), p.u(i), scale, m_eq_ + i, -1);
  }
  for (int i = 0; i < n_; ++i) {
    if (bound_side_[i] != 0) continue;
    consider(x_(i) - p.lb(i), p.lb(i), 1.0, m_eq_ + m_in_ + i, 1);
    consider(p.ub(i) - x_(i), p.ub(i), 1.0, m_eq_ + m_in_ + i, -1);
  }
  return worst;
}

// At a candidate optimum, what was set aside must hold: the left-out
// degenerate constraints within their tolerance, the dependent equality
// rows implied by the active ones.
int ActiveSetSolver::FirstUnsatisfiedSetAside(const QpProblem& p, int* side) const {
  for (std::size_t j = 0; j < left_out_id_.size(); ++j) {
    const int id = left_out_id_[j];
    const double b = Rhs(p, id, left_out_side_[j]);
    if (NormalDot(id, left_out_side_[j], x_) - b <
        -config_.degenerate_tolerance * std::max(1.0, std::abs(b))) {
      *side = left_out_side_[j];
      return id;
    }
  }
  for (const int i : dependent_eq_) {
    const double residual = At_.col(i).dot(x_) - p.b_eq(i);
    if (std::abs(residual) > options_.tolerance * std::max(1.0, std::abs(p.b_eq(i)))) {
      *side = 1;
      return i;
    }
  }
  return -1;
}

// Primal-dual steps along the direction of constraint (id, side), dropping
// the active constraints whose multipliers reach zero, until it is active
// (or left out as degenerate, or shown infeasible).
ActiveSetSolver::StepResult ActiveSetSolver::StepUntilActive(const QpProblem& p, int id,
                                                             int side) {
  double u_p = 0.0;
  for (;;) {
    ComputeD(id, side);
    ComputeStep();
    double t1 = kInf;  // the partial step: an active multiplier reaches 0
    int k = -1;
    for (int j = q_eq_; j < q_; ++j) {
      if (r_(j) > 0.0) {
        const double t = std::max(0.0, u_(j)) / r_(j);
        if (t < t1) {
          t1 = t;
          k = j;
        }
      }
    }
    const double d2_norm = q_ < n_ ? d_.tail(n_ - q_).norm() : 0.0;
    const bool addable = d2_norm > config_.dependency_tolerance * d_.norm();
    const double b = Rhs(p, id, side);
    const double s = NormalDot(id, side, x_) - b;
    const double t2 = addable ? -s / (d2_norm * d2_norm) : kInf;  // the full step
    if (!addable && k < 0 && u_p == 0.0 &&
        -s <= config_.degenerate_tolerance * std::max(1.0, std::abs(b))) {
      // Degenerate: implied by the active set up to rounding (a vertex
      // where one more constraint passes through). Checked again at the end.
      SetActiveSide(id, kLeftOut);
      left_out_id_.push_back(id);
      left_out_side_.push_back(side);
      return StepResult::kLeftOut;
    }
    if (!addable && k < 0) return StepResult::kInfeasible;
    if (solution_.iterations >= options_.max_iterations) return StepResult::kMaxIterations;
    ++solution_.iterations;
    const double t = std::min(t1, t2);
    if (addable) x_.noalias() += t * z_;
    for (int j = 0; j < q_; ++j) u_(j) -= t * r_(j);
    u_p += t;
    if (addable && t2 <= t1) {
      // d is still J^T n_p: J has not changed since ComputeD.
      return AddToFactor(id, side, u_p) ? StepResult::kActive : StepResult::kNumericalError;
    }
    u_(k) = 0.0;
    DropFromFactor(k);
  }
}

// Reports `id` (whose direction and step were just computed) and the active
// constraints that combine against it.
void ActiveSetSolver::FinishInfeasible(const QpProblem& p, int id) {
  const double r_max = q_ > 0 ? r_.head(q_).cwiseAbs().maxCoeff() : 0.0;
  ReportCertificate(id, 1e-9 * std::max(1.0, r_max));
  Finish(p, SolverStatus::kInfeasible);
}

}  // namespace wbc::controllers
