#include "controllers/solvers/active_set_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "controllers/solvers/ipopt_solver.h"
#include "tests/controllers/solvers/random_qp.h"
// Counts malloc (which both operator new and Eigen use) in a window.
#include "tests/support/malloc_counter.h"

namespace wbc::controllers {
namespace {

using testing::Kkt;
using testing::KktResiduals;
using testing::MakeRandomQp;
using testing::Objective;
using testing::PrimalViolation;
using testing::RandomQpSpec;
using testing::RelativeViolation;
using testing::SolveEqualityQp;

constexpr double kInf = std::numeric_limits<double>::infinity();

// KKT conditions of p at the active-set solution (multipliers included).
void CheckKkt(const QpProblem& p, const QpSolution& s,
              const QpMultipliers& m) {
  const KktResiduals r = Kkt(p, s.x, m);
  const double scale =
      1.0 + (p.H * s.x).cwiseAbs().maxCoeff() + p.g.cwiseAbs().maxCoeff();
  INFO("stationarity " << r.stationarity << " primal " << r.primal
                       << " complementarity " << r.complementarity
                       << " dual sign " << r.dual_sign);
  CHECK(r.stationarity <= 1e-8 * scale);
  CHECK(RelativeViolation(p, s.x) <= 1e-8);
  CHECK(r.complementarity <= 1e-8 * scale);
  CHECK(r.dual_sign <= 1e-8 * scale);
}

// A QP of the stack's shape, feasible by construction (x0): n = 35,
// m_eq in [0, 25] (some rows combinations of others, consistent), m_in in
// [0, 60] two-sided rows (some one-sided, some l == u), bounds on a random
// subset of the variables, H = T^T T + eps I with T of 3..40 rows (so H is
// close to singular when T has fewer rows than n), in 30 % of them with
// about half of T's columns zero.
QpProblem MakeStackLikeQp(std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> slack(0.05, 1.0);
  auto randint = [&](int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(*rng);
  };
  auto randn = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = normal(*rng);
    return m;
  };
  const int n = 35;
  const int m_eq = randint(0, 25);
  const int m_in = randint(0, 60);
  QpProblem p;
  p.Resize(n, m_eq, m_in);
  Eigen::MatrixXd T = randn(randint(3, 40), n);
  // Sometimes columns the objective does not touch (the arms at a level of
  // feet contacts): H couples those variables to none, and Factorize takes
  // them apart from the dense block.
  if (unit(*rng) < 0.3) {
    for (int j = 0; j < n; ++j) {
      if (unit(*rng) < 0.5) T.col(j).setZero();
    }
  }
  // Mostly the stack's objective, g = -T^T b (eps as small as the stack's
  // 1e-6); sometimes a g with a component in the near-null space of H, so
  // that the unconstrained minimum is far away (larger eps then).
  const bool stack_like = unit(*rng) < 0.8;
  const double eps = stack_like ? std::pow(10.0, -6.0 + 4.0 * unit(*rng))
                                : std::pow(10.0, -4.0 + 2.0 * unit(*rng));
  p.H = T.transpose() * T + eps * Eigen::MatrixXd::Identity(n, n);
  if (stack_like) {
    p.g = -T.transpose() * ((1.0 + 10.0 * unit(*rng)) * randn(T.rows(), 1));
  } else {
    p.g = (1.0 + 20.0 * unit(*rng)) * randn(n, 1);
  }
  const Eigen::VectorXd x0 = randn(n, 1);
  p.A_eq = randn(m_eq, n);
  // Some rows dependent: a combination of two earlier rows.
  for (int i = 2; i < m_eq; ++i) {
    if (unit(*rng) < 0.15) {
      p.A_eq.row(i) = normal(*rng) * p.A_eq.row(randint(0, i - 1)) +
                      normal(*rng) * p.A_eq.row(randint(0, i - 1));
    }
  }
  p.b_eq = p.A_eq * x0;
  p.C = randn(m_in, n);
  const Eigen::VectorXd cx0 = p.C * x0;
  for (int i = 0; i < m_in; ++i) {
    const double kind = unit(*rng);
    p.l(i) = kind < 0.15 ? -kInf : cx0(i) - slack(*rng);
    p.u(i) = kind > 0.85 ? kInf : cx0(i) + slack(*rng);
    if (kind > 0.5 && kind < 0.53) p.l(i) = p.u(i) = cx0(i);  // l == u
  }
  const double bounded = unit(*rng);
  for (int i = 0; i < n; ++i) {
    if (unit(*rng) < bounded) {
      p.lb(i) = x0(i) - slack(*rng);
      p.ub(i) = x0(i) + slack(*rng);
    }
  }
  return p;
}

SolverOptions Options(bool warm = true) {
  SolverOptions o;
  o.back_end = "active-set";
  o.warm_start = warm;
  return o;
}

TEST_CASE("active-set agrees with ipopt on 1000 random stack-sized QPs",
          "[solvers][active-set]") {
  std::mt19937 rng(20261213);
  // Random QPs far from the solution need more steps than the stack's
  // warm-started ones; the default cap (200) is about real-time budgets.
  SolverOptions options = Options(false);
  options.max_iterations = 2000;
  ActiveSetSolver active_set(options);
  SolverOptions ipopt_options;
  IpoptSolver ipopt(ipopt_options);
  double ipopt_s = 0.0;
  double active_set_s = 0.0;
  int max_iterations = 0;
  int regularised = 0;
  int ipopt_worse = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const QpProblem p = MakeStackLikeQp(&rng);
    INFO("trial " << trial << " m_eq " << p.num_equalities() << " m_in "
                  << p.num_inequalities());
    auto t0 = std::chrono::steady_clock::now();
    const QpSolution& a = active_set.Solve(p);
    auto t1 = std::chrono::steady_clock::now();
    const QpSolution& b = ipopt.Solve(p);
    auto t2 = std::chrono::steady_clock::now();
    active_set_s += std::chrono::duration<double>(t1 - t0).count();
    ipopt_s += std::chrono::duration<double>(t2 - t1).count();
    REQUIRE(a.status == SolverStatus::kSolved);
    REQUIRE(b.status == SolverStatus::kSolved);
    max_iterations = std::max(max_iterations, a.iterations);
    if (active_set.last_regularisation() > 0.0) ++regularised;
    CheckKkt(p, a, active_set.multipliers());
    CHECK(RelativeViolation(p, b.x) <= 1e-8);
    const double fa = Objective(p, a.x);
    const double fb = Objective(p, b.x);
    INFO("active-set " << fa << " ipopt " << fb);
    // Agreement; where Ipopt stops early on an ill-conditioned H its
    // (feasible) point is worse, never better: the active-set point passed
    // the KKT check above, which certifies optimality. Those are counted.
    const double gap = 1e-6 * std::max(1.0, std::abs(fb));
    CHECK(fa <= fb + gap);
    if (fa < fb - gap) {
      ++ipopt_worse;
    } else {
      CHECK(std::abs(fa - fb) <= gap);
    }
    CHECK(std::abs(a.objective - fa) <= 1e-9 * std::max(1.0, std::abs(fa)));
  }
  std::cout << "1000 QPs: active-set " << active_set_s << " s, ipopt "
            << ipopt_s << " s, max active-set iterations " << max_iterations
            << ", regularised " << regularised
            << ", ipopt's objective higher by > 1e-6 rel: " << ipopt_worse
            << "\n";
  CHECK(ipopt_worse <= 20);
}

TEST_CASE("active-set solves equality-only QPs exactly, dependent rows too",
          "[solvers][active-set]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  ActiveSetSolver solver(Options());
  for (int trial = 0; trial < 1000; ++trial) {
    RandomQpSpec spec;
    spec.m_eq = 1 + trial % 30;
    spec.m_in = 0;
    spec.bounds = false;
    spec.task_rows = 3 + trial % 38;
    spec.eps = 1e-3;
    QpProblem p = MakeRandomQp(spec, &rng);
    // The independent rows give the reference; then add dependent copies.
    const Eigen::VectorXd expected = SolveEqualityQp(p.H, p.g, p.A_eq, p.b_eq);
    const int m = spec.m_eq;
    const int extra = trial % 3;
    QpProblem q = p;
    q.Resize(spec.n, m + extra, 0);
    q.H = p.H;
    q.g = p.g;
    q.A_eq.topRows(m) = p.A_eq;
    q.b_eq.head(m) = p.b_eq;
    for (int k = 0; k < extra; ++k) {
      const double a = normal(rng), b = normal(rng);
      q.A_eq.row(m + k) = a * p.A_eq.row(0) + b * p.A_eq.row(m - 1);
      q.b_eq(m + k) = a * p.b_eq(0) + b * p.b_eq(m - 1);
    }
    const QpSolution& s = solver.Solve(q);
    INFO("trial " << trial);
    REQUIRE(s.status == SolverStatus::kSolved);
    CHECK((s.x - expected).norm() <= 1e-7 * (1.0 + expected.norm()));
    CHECK(RelativeViolation(q, s.x) <= 1e-8);
    CHECK(solver.active_set_size() == m);
  }
}

TEST_CASE("active-set handles a singular H by regularising",
          "[solvers][active-set]") {
  std::mt19937 rng(11);
  SolverOptions ipopt_options;
  IpoptSolver ipopt(ipopt_options);
  ActiveSetSolver solver(Options());
  for (int trial = 0; trial < 50; ++trial) {
    RandomQpSpec spec;
    spec.task_rows = 5;
    spec.eps = 0.0;  // H = T^T T, rank 5
    spec.bounds = true;  // keeps the problem bounded
    spec.m_eq = 4;
    spec.m_in = 20;
    const QpProblem p = MakeRandomQp(spec, &rng);
    const QpSolution& a = solver.Solve(p);
    INFO("trial " << trial);
    REQUIRE(a.status == SolverStatus::kSolved);
    CHECK(solver.last_regularisation() > 0.0);
    CHECK(RelativeViolation(p, a.x) <= 1e-8);
    const double fa = Objective(p, a.x);
    const QpSolution& b = ipopt.Solve(p);
    REQUIRE(b.status == SolverStatus::kSolved);
    const double fb = Objective(p, b.x);
    CHECK(std::abs(fa - fb) <= 1e-6 * std::max(1.0, std::abs(fb)));
  }
}

// A small problem: min |x - target|^2 over x in R^4.
QpProblem SmallQp(int m_eq, int m_in) {
  QpProblem p;
  p.Resize(4, m_eq, m_in);
  p.H = 2.0 * Eigen::MatrixXd::Identity(4, 4);
  p.g << -2.0, -4.0, 6.0, 1.0;  // target (1, 2, -3, -0.5)
  return p;
}

TEST_CASE("active-set reports a bound contradicting a row",
          "[solvers][active-set]") {
  QpProblem p = SmallQp(0, 3);
  p.C.row(0) << 1.0, 1.0, 0.0, 0.0;  // x0 + x1 >= 5 ...
  p.l(0) = 5.0;
  p.C.row(1) << 0.0, 0.0, 1.0, 1.0;  // irrelevant
  p.u(1) = 10.0;
  p.C.row(2) << 0.0, 0.0, 0.0, 1.0;  // irrelevant
  p.l(2) = -10.0;
  p.ub(0) = 1.0;  // ... with x0 <= 1, x1 <= 2
  p.ub(1) = 2.0;
  p.lb(3) = -1.0;  // irrelevant, active
  p.lb(2) = -2.0;  // irrelevant, active
  ActiveSetSolver solver(Options());
  const QpSolution& s = solver.Solve(p);
  REQUIRE(s.status == SolverStatus::kInfeasible);
  CHECK(s.infeasible_rows == std::vector<int>{0});
  CHECK(s.infeasible_bounds == std::vector<int>{0, 1});
  CHECK(s.infeasible_equalities.empty());
}

TEST_CASE("active-set reports two contradicting rows",
          "[solvers][active-set]") {
  QpProblem p = SmallQp(1, 4);
  p.A_eq.row(0) << 0.0, 0.0, 0.0, 1.0;  // x3 = 0
  p.C.row(0) << 1.0, 0.0, 0.0, 0.0;  // irrelevant
  p.u(0) = 0.5;
  p.C.row(1) << 1.0, 2.0, 0.0, 0.0;  // x0 + 2 x1 >= 8
  p.l(1) = 8.0;
  p.C.row(2) << 0.0, 0.0, 1.0, 0.0;  // irrelevant
  p.l(2) = -1.0;
  p.C.row(3) << -2.0, -4.0, 0.0, 0.0;  // 2 x0 + 4 x1 >= -6 ... <= 6
  p.l(3) = -6.0;
  p.u(3) = 20.0;
  ActiveSetSolver solver(Options());
  const QpSolution& s = solver.Solve(p);
  REQUIRE(s.status == SolverStatus::kInfeasible);
  CHECK(s.infeasible_rows == std::vector<int>{1, 3});
  CHECK(s.infeasible_bounds.empty());
  CHECK(s.infeasible_equalities.empty());
}

TEST_CASE("active-set leaves out a degenerate constraint within its tolerance",
          "[solvers][active-set]") {
  // x0 <= 1 (bound) against x0 + 0 x1 >= 1 + gap (row): for a gap at
  // rounding level (as between stack levels) solved, otherwise infeasible.
  for (const double gap : {1e-8, 1e-3}) {
    for (const double tolerance : {0.0, 1e-6}) {
      QpProblem p = SmallQp(0, 1);
      p.ub(0) = 1.0;
      p.C.row(0) << 1.0, 0.0, 0.0, 0.0;
      p.l(0) = 1.0 + gap;
      ActiveSetConfig config;
      config.degenerate_tolerance = tolerance;
      ActiveSetSolver solver(Options(), config);
      const QpSolution& s = solver.Solve(p);
      INFO("gap " << gap << " tolerance " << tolerance);
      if (gap < tolerance) {
        REQUIRE(s.status == SolverStatus::kSolved);
        CHECK(PrimalViolation(p, s.x) <= gap * 1.000001);
        CHECK(std::abs(s.x(0) - 1.0) <= 2 * gap);
      } else {
        REQUIRE(s.status == SolverStatus::kInfeasible);
        CHECK(s.infeasible_rows == std::vector<int>{0});
        CHECK(s.infeasible_bounds == std::vector<int>{0});
      }
    }
  }
}

TEST_CASE("active-set reports l > u and lb > ub directly",
          "[solvers][active-set]") {
  QpProblem p = SmallQp(0, 2);
  p.C.row(1) << 1.0, 1.0, 1.0, 1.0;
  p.l(1) = 1.0;
  p.u(1) = 0.0;
  p.lb(2) = 3.0;
  p.ub(2) = 2.0;
  ActiveSetSolver solver(Options());
  const QpSolution& s = solver.Solve(p);
  REQUIRE(s.status == SolverStatus::kInfeasible);
  CHECK(s.infeasible_rows == std::vector<int>{1});
  CHECK(s.infeasible_bounds == std::vector<int>{2});
}

TEST_CASE("active-set reports inconsistent dependent equalities",
          "[solvers][active-set]") {
  QpProblem p = SmallQp(4, 0);
  p.A_eq.row(0) << 1.0, 0.0, 0.0, 0.0;
  p.A_eq.row(1) << 0.0, 1.0, 1.0, 0.0;
  p.A_eq.row(2) << 0.0, 0.0, 0.0, 1.0;  // not involved
  p.A_eq.row(3) << 2.0, -1.0, -1.0, 0.0;  // 2 row0 - row1
  p.b_eq << 1.0, 2.0, 0.0, 0.5;           // 2*1 - 2 = 0 != 0.5
  ActiveSetSolver solver(Options());
  const QpSolution& s = solver.Solve(p);
  REQUIRE(s.status == SolverStatus::kInfeasible);
  CHECK(s.infeasible_equalities == std::vector<int>{0, 1, 3});
  CHECK(s.infeasible_rows.empty());
  // Made consistent, it solves, and the dependent row holds.
  p.b_eq(3) = 0.0;
  const QpSolution& t = solver.Solve(p);
  REQUIRE(t.status == SolverStatus::kSolved);
  CHECK((p.A_eq * t.x - p.b_eq).cwiseAbs().maxCoeff() <= 1e-12);
}

TEST_CASE("active-set stops at max_iterations", "[solvers][active-set]") {
  std::mt19937 rng(3);
  RandomQpSpec spec;
  spec.m_eq = 5;
  spec.m_in = 40;
  spec.gradient_scale = 50.0;
  const QpProblem p = MakeRandomQp(spec, &rng);
  ActiveSetSolver full(Options(false));
  const QpSolution& reference = full.Solve(p);
  REQUIRE(reference.status == SolverStatus::kSolved);
  REQUIRE(reference.iterations > 1);
  SolverOptions capped = Options(false);
  capped.max_iterations = 1;
  ActiveSetSolver solver(capped);
  const QpSolution& s = solver.Solve(p);
  CHECK(s.status == SolverStatus::kMaxIterations);
  CHECK(s.iterations == 1);
  CHECK(s.x.allFinite());
}

TEST_CASE("active-set warm start: an unchanged problem takes no iterations",
          "[solvers][active-set]") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const QpProblem p = MakeStackLikeQp(&rng);
    ActiveSetSolver solver(Options(true));
    const QpSolution& first = solver.Solve(p);
    REQUIRE(first.status == SolverStatus::kSolved);
    const Eigen::VectorXd x1 = first.x;
    const int cold_iterations = first.iterations;
    CHECK_FALSE(solver.last_solve_warm());
    const QpSolution& second = solver.Solve(p);
    INFO("trial " << trial << " cold iterations " << cold_iterations);
    REQUIRE(second.status == SolverStatus::kSolved);
    CHECK(second.iterations == 0);
    CHECK((second.x - x1).norm() <= 1e-9 * (1.0 + x1.norm()));
    if (cold_iterations > 0) CHECK(solver.last_solve_warm());
  }
}

// p = base moved a little at tick: g, b_eq, the row limits and the bounds
// (element by element: no allocation). Slow enough for a 1 kHz tick.
void Drift(const QpProblem& base, int tick, QpProblem* p) {
  for (int i = 0; i < p->num_variables(); ++i) {
    p->g(i) = base.g(i) + 2.0 * std::sin(0.01 * tick + i);
    p->lb(i) = base.lb(i) + 0.01 * std::cos(0.02 * tick + i);
    p->ub(i) = base.ub(i) + 0.01 * std::sin(0.03 * tick + i);
  }
  for (int i = 0; i < p->num_inequalities(); ++i) {
    const double shift = 0.01 * std::sin(0.05 * tick + 3 * i);
    p->l(i) = base.l(i) + shift;
    p->u(i) = base.u(i) + shift;
  }
  for (int i = 0; i < p->num_equalities(); ++i) {
    p->b_eq(i) = base.b_eq(i) + 0.01 * std::cos(0.01 * tick + i);
  }
}

TEST_CASE("active-set warm solves of a drifting problem match cold solves",
          "[solvers][active-set]") {
  std::mt19937 rng(9);
  for (int sequence = 0; sequence < 10; ++sequence) {
    RandomQpSpec spec;
    spec.m_eq = 12;
    spec.m_in = 29;
    spec.task_rows = 20;
    const QpProblem base = MakeRandomQp(spec, &rng);
    QpProblem p = base;
    ActiveSetSolver warm(Options(true));
    ActiveSetSolver cold(Options(false));
    long warm_iterations = 0;
    long cold_iterations = 0;
    int warm_starts = 0;
    for (int tick = 0; tick < 200; ++tick) {
      Drift(base, tick, &p);
      const QpSolution& a = warm.Solve(p);
      const QpSolution& b = cold.Solve(p);
      INFO("sequence " << sequence << " tick " << tick);
      REQUIRE(a.status == b.status);
      if (a.status != SolverStatus::kSolved) continue;
      if (warm.last_solve_warm()) ++warm_starts;
      CHECK((a.x - b.x).norm() <= 1e-8 * (1.0 + b.x.norm()));
      CHECK(RelativeViolation(p, a.x) <= 1e-8);
      warm_iterations += a.iterations;
      cold_iterations += b.iterations;
    }
    CHECK(warm_starts == 199);  // all but the first
    CHECK(warm_iterations < cold_iterations);
  }
}

TEST_CASE("active-set allocates nothing over 1000 warm solves",
          "[solvers][active-set]") {
  std::mt19937 rng(13);
  RandomQpSpec spec;
  spec.m_eq = 12;
  spec.m_in = 29;
  spec.task_rows = 20;
  const QpProblem base = MakeRandomQp(spec, &rng);
  QpProblem p = base;
  ActiveSetSolver solver(Options(true));
  REQUIRE(solver.Solve(p).status == SolverStatus::kSolved);
  int solved = 0;
  long iterations = 0;
  const long allocations = wbc::test::CountAllocations([&] {
    for (int tick = 0; tick < 1000; ++tick) {
      Drift(base, tick, &p);
      const QpSolution& s = solver.Solve(p);
      if (s.status == SolverStatus::kSolved) ++solved;
      iterations += s.iterations;
    }
  });
  CHECK(allocations == 0);
  CHECK(solved == 1000);
  CHECK(iterations > 0);  // the active set did change on the way
  // Infeasible and max-iteration outcomes allocate nothing either.
  QpProblem bad = p;
  bad.lb(0) = 1.0;
  bad.ub(0) = 0.0;
  SolverOptions capped = Options(true);
  capped.max_iterations = 1;
  ActiveSetSolver capped_solver(capped);
  capped_solver.Solve(bad);
  capped_solver.Solve(p);
  const long more = wbc::test::CountAllocations([&] {
    for (int k = 0; k < 10; ++k) {
      capped_solver.Solve(bad);
      capped_solver.Solve(p);
    }
  });
  CHECK(more == 0);
}

TEST_CASE("active-set: after Reserve the first solve allocates nothing",
          "[solvers][active-set]") {
  std::mt19937 rng(17);
  RandomQpSpec spec;
  spec.m_eq = 0;
  spec.m_in = 29;
  spec.task_rows = 12;
  const QpProblem p = MakeRandomQp(spec, &rng);
  ActiveSetSolver solver(Options(true));
  solver.Reserve(p.num_variables(), p.num_equalities(), p.num_inequalities());
  SolverStatus status = SolverStatus::kNumericalError;
  const long allocations = wbc::test::CountAllocations([&] {
    solver.Reserve(p.num_variables(), p.num_equalities(), p.num_inequalities());  // again: nothing
    status = solver.Solve(p).status;
  });
  CHECK(status == SolverStatus::kSolved);
  CHECK(allocations == 0);
  // Without it, the first solve sizes the arrays (the reason for Reserve).
  ActiveSetSolver fresh(Options(true));
  CHECK(wbc::test::CountAllocations([&] { fresh.Solve(p); }) > 0);
}

TEST_CASE("MakeQpSolver makes the active-set back-end",
          "[solvers][active-set]") {
  const std::unique_ptr<QpSolver> solver = MakeQpSolver(Options());
  REQUIRE(solver != nullptr);
  CHECK(std::string(solver->name()) == "active-set");
  SolverOptions bad = Options();
  bad.max_iterations = 0;
  CHECK_THROWS_AS(MakeQpSolver(bad), std::invalid_argument);
  bad.max_iterations = 10;
  bad.tolerance = -1.0;
  CHECK_THROWS_AS(MakeQpSolver(bad), std::invalid_argument);
}

TEST_CASE("active-set rejects inconsistent sizes", "[solvers][active-set]") {
  QpProblem p = SmallQp(1, 1);
  p.l.resize(3);
  ActiveSetSolver solver(Options());
  CHECK_THROWS_AS(solver.Solve(p), std::invalid_argument);
}

}  // namespace
}  // namespace wbc::controllers
