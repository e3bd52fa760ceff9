#pragma once
// Test helpers: random QPs that are feasible by construction, an exact
// equality-constrained QP solve, and a KKT check in Ipopt's sign convention.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/solvers/ipopt_solver.h"
#include "controllers/solvers/qp_problem.h"

namespace wbc::controllers::testing {

struct RandomQpSpec {
  int n = 35;
  int m_eq = 10;
  int m_in = 30;
  int task_rows = -1;   // H = J^T J + eps I with J (task_rows x n); -1: n
  double eps = 1e-3;    // regularisation of H
  double gradient_scale = 10.0;  // |g| large enough to activate constraints
  bool bounds = true;   // finite lb, ub around x0
};

// A problem with a known feasible point x0: b_eq = A_eq x0, l < C x0 < u
// (some rows one-sided), lb < x0 < ub, with slacks in [0.05, 1].
inline QpProblem MakeRandomQp(const RandomQpSpec& spec, std::mt19937* rng,
                              Eigen::VectorXd* x0_out = nullptr) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> slack(0.05, 1.0);
  std::uniform_int_distribution<int> side(0, 5);
  auto randn = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = normal(*rng);
    return m;
  };
  const double inf = std::numeric_limits<double>::infinity();
  QpProblem p;
  p.Resize(spec.n, spec.m_eq, spec.m_in);
  const int rows = spec.task_rows < 0 ? spec.n : spec.task_rows;
  const Eigen::MatrixXd J = randn(rows, spec.n);
  p.H = J.transpose() * J +
        spec.eps * Eigen::MatrixXd::Identity(spec.n, spec.n);
  p.g = spec.gradient_scale * randn(spec.n, 1);
  const Eigen::VectorXd x0 = randn(spec.n, 1);
  p.A_eq = randn(spec.m_eq, spec.n);
  p.b_eq = p.A_eq * x0;
  p.C = randn(spec.m_in, spec.n);
  const Eigen::VectorXd cx0 = p.C * x0;
  for (int i = 0; i < spec.m_in; ++i) {
    const int s = side(*rng);  // 0: upper only, 1: lower only, else both
    p.l(i) = s == 0 ? -inf : cx0(i) - slack(*rng);
    p.u(i) = s == 1 ? inf : cx0(i) + slack(*rng);
  }
  if (spec.bounds) {
    for (int i = 0; i < spec.n; ++i) {
      p.lb(i) = x0(i) - slack(*rng);
      p.ub(i) = x0(i) + slack(*rng);
    }
  }
  if (x0_out != nullptr) *x0_out = x0;
  return p;
}

// The exact minimiser of 1/2 x'Hx + g'x s.t. A x = b (KKT system, H positive
// definite on the null space of A, A full row rank).
inline Eigen::VectorXd SolveEqualityQp(const Eigen::MatrixXd& H,
                                       const Eigen::VectorXd& g,
                                       const Eigen::MatrixXd& A,
                                       const Eigen::VectorXd& b) {
  const int n = static_cast<int>(H.rows());
  const int m = static_cast<int>(A.rows());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = H;
  K.topRightCorner(n, m) = A.transpose();
  K.bottomLeftCorner(m, n) = A;
  Eigen::VectorXd rhs(n + m);
  rhs << -g, b;
  return K.fullPivLu().solve(rhs).head(n);
}

inline double Objective(const QpProblem& p, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(p.H * x) + p.g.dot(x);
}

// Largest violation of the constraints of p at x (>= 0).
inline double PrimalViolation(const QpProblem& p, const Eigen::VectorXd& x) {
  double v = 0.0;
  if (p.num_equalities() > 0)
    v = (p.A_eq * x - p.b_eq).cwiseAbs().maxCoeff();
  if (p.num_inequalities() > 0) {
    const Eigen::VectorXd cx = p.C * x;
    v = std::max(v, (p.l - cx).maxCoeff());
    v = std::max(v, (cx - p.u).maxCoeff());
  }
  v = std::max(v, (p.lb - x).maxCoeff());
  v = std::max(v, (x - p.ub).maxCoeff());
  return std::max(v, 0.0);
}

// Largest violation of p at x, each constraint relative to max(1, |bound|).
inline double RelativeViolation(const QpProblem& p, const Eigen::VectorXd& x) {
  double v = 0.0;
  auto check = [&](double value, double lo, double hi) {
    if (std::isfinite(lo)) v = std::max(v, (lo - value) / std::max(1.0, std::abs(lo)));
    if (std::isfinite(hi)) v = std::max(v, (value - hi) / std::max(1.0, std::abs(hi)));
  };
  const Eigen::VectorXd ax = p.A_eq * x;
  for (int i = 0; i < p.num_equalities(); ++i) check(ax(i), p.b_eq(i), p.b_eq(i));
  const Eigen::VectorXd cx = p.C * x;
  for (int i = 0; i < p.num_inequalities(); ++i) check(cx(i), p.l(i), p.u(i));
  for (int i = 0; i < p.num_variables(); ++i) check(x(i), p.lb(i), p.ub(i));
  return v;
}

struct KktResiduals {
  double stationarity = 0.0;     // |Hx + g + A'le + C'li - zl + zu|_inf
  double primal = 0.0;           // PrimalViolation
  double complementarity = 0.0;  // max |multiplier * distance to its bound|
  double dual_sign = 0.0;        // largest wrong-signed multiplier
};

inline KktResiduals Kkt(const QpProblem& p, const Eigen::VectorXd& x,
                        const QpMultipliers& m) {
  KktResiduals r;
  Eigen::VectorXd grad = p.H * x + p.g - m.z_lower + m.z_upper;
  if (p.num_equalities() > 0) grad += p.A_eq.transpose() * m.lambda_eq;
  if (p.num_inequalities() > 0) grad += p.C.transpose() * m.lambda_in;
  r.stationarity = grad.cwiseAbs().maxCoeff();
  r.primal = PrimalViolation(p, x);
  auto pair = [&](double mult, double lo, double hi, double value) {
    // mult < 0 pairs with the lower bound, mult > 0 with the upper one.
    if (mult < 0.0) {
      if (std::isinf(lo)) r.dual_sign = std::max(r.dual_sign, -mult);
      else r.complementarity =
          std::max(r.complementarity, -mult * std::abs(value - lo));
    } else if (mult > 0.0) {
      if (std::isinf(hi)) r.dual_sign = std::max(r.dual_sign, mult);
      else r.complementarity =
          std::max(r.complementarity, mult * std::abs(hi - value));
    }
  };
  if (p.num_inequalities() > 0) {
    const Eigen::VectorXd cx = p.C * x;
    for (int i = 0; i < p.num_inequalities(); ++i)
      pair(m.lambda_in(i), p.l(i), p.u(i), cx(i));
  }
  for (int i = 0; i < p.num_variables(); ++i) {
    r.dual_sign = std::max(r.dual_sign, -m.z_lower(i));
    r.dual_sign = std::max(r.dual_sign, -m.z_upper(i));
    pair(-m.z_lower(i), p.lb(i), p.ub(i), x(i));
    pair(m.z_upper(i), p.lb(i), p.ub(i), x(i));
  }
  return r;
}

// The objective of the equality QP over the constraints that are active at x
// (within tol): an independent value for the optimum once the active set is
// known.
inline double ActiveSetObjective(const QpProblem& p, const Eigen::VectorXd& x,
                                 double tol) {
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> rhs;
  for (int i = 0; i < p.num_equalities(); ++i) {
    rows.push_back(p.A_eq.row(i));
    rhs.push_back(p.b_eq(i));
  }
  const Eigen::VectorXd cx = p.C * x;
  for (int i = 0; i < p.num_inequalities(); ++i) {
    if (std::abs(cx(i) - p.l(i)) < tol) {
      rows.push_back(p.C.row(i));
      rhs.push_back(p.l(i));
    } else if (std::abs(cx(i) - p.u(i)) < tol) {
      rows.push_back(p.C.row(i));
      rhs.push_back(p.u(i));
    }
  }
  for (int i = 0; i < p.num_variables(); ++i) {
    Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(p.num_variables());
    e(i) = 1.0;
    if (std::abs(x(i) - p.lb(i)) < tol) {
      rows.push_back(e);
      rhs.push_back(p.lb(i));
    } else if (std::abs(x(i) - p.ub(i)) < tol) {
      rows.push_back(e);
      rhs.push_back(p.ub(i));
    }
  }
  Eigen::MatrixXd A(static_cast<int>(rows.size()), p.num_variables());
  Eigen::VectorXd b(static_cast<int>(rows.size()));
  for (int i = 0; i < A.rows(); ++i) {
    A.row(i) = rows[i];
    b(i) = rhs[i];
  }
  return Objective(p, SolveEqualityQp(p.H, p.g, A, b));
}

}  // namespace wbc::controllers::testing
