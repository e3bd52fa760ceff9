#include "controllers/solvers/ipopt_solver.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "tests/controllers/solvers/random_qp.h"

namespace wbc::controllers {
namespace {

using testing::ActiveSetObjective;
using testing::Kkt;
using testing::KktResiduals;
using testing::MakeRandomQp;
using testing::Objective;
using testing::RandomQpSpec;
using testing::SolveEqualityQp;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Checks the KKT conditions of `p` at the solver's x and multipliers.
// Stationarity is relative to the size of the gradient terms.
void CheckKkt(const QpProblem& p, const QpSolution& s,
              const QpMultipliers& m) {
  const KktResiduals r = Kkt(p, s.x, m);
  const double scale =
      1.0 + (p.H * s.x).cwiseAbs().maxCoeff() + p.g.cwiseAbs().maxCoeff();
  INFO("stationarity " << r.stationarity << " primal " << r.primal
                       << " complementarity " << r.complementarity
                       << " dual sign " << r.dual_sign);
  CHECK(r.stationarity <= 1e-6 * scale);
  CHECK(r.primal <= 1e-8);
  CHECK(r.complementarity <= 1e-6 * scale);
  CHECK(r.dual_sign <= 1e-8 * scale);
}

// Runs fn with stdout and stderr redirected to a temporary file; returns
// what was written.
template <typename Fn>
std::string CaptureOutput(Fn fn) {
  std::fflush(stdout);
  std::fflush(stderr);
  std::cout.flush();
  std::FILE* tmp = std::tmpfile();
  REQUIRE(tmp != nullptr);
  const int saved_out = dup(1);
  const int saved_err = dup(2);
  dup2(fileno(tmp), 1);
  dup2(fileno(tmp), 2);
  fn();
  std::fflush(stdout);
  std::fflush(stderr);
  std::cout.flush();
  dup2(saved_out, 1);
  dup2(saved_err, 2);
  close(saved_out);
  close(saved_err);
  std::string text;
  std::rewind(tmp);
  for (int c = std::fgetc(tmp); c != EOF; c = std::fgetc(tmp)) {
    text.push_back(static_cast<char>(c));
  }
  std::fclose(tmp);
  return text;
}

TEST_CASE("ipopt: unconstrained strictly convex QP matches -H^-1 g",
          "[solvers][ipopt]") {
  std::mt19937 rng(1);
  RandomQpSpec spec;
  spec.m_eq = 0;
  spec.m_in = 0;
  spec.bounds = false;
  const QpProblem p = MakeRandomQp(spec, &rng);
  IpoptSolver solver{SolverOptions()};
  const QpSolution& s = solver.Solve(p);
  REQUIRE(s.status == SolverStatus::kSolved);
  const Eigen::VectorXd exact = p.H.ldlt().solve(-p.g);
  CHECK((s.x - exact).cwiseAbs().maxCoeff() <=
        1e-6 * (1.0 + exact.cwiseAbs().maxCoeff()));
  CHECK(s.objective == Approx(Objective(p, exact)).epsilon(1e-6));
  CHECK(s.iterations >= 0);
}

TEST_CASE("ipopt: equality-only QPs match the exact KKT solution",
          "[solvers][ipopt]") {
  std::mt19937 rng(2);
  IpoptSolver solver{SolverOptions()};
  for (int m_eq : {1, 5, 12, 20}) {
    RandomQpSpec spec;
    spec.m_eq = m_eq;
    spec.m_in = 0;
    spec.bounds = false;
    const QpProblem p = MakeRandomQp(spec, &rng);
    const QpSolution& s = solver.Solve(p);
    INFO("m_eq = " << m_eq);
    REQUIRE(s.status == SolverStatus::kSolved);
    const Eigen::VectorXd exact = SolveEqualityQp(p.H, p.g, p.A_eq, p.b_eq);
    CHECK((s.x - exact).cwiseAbs().maxCoeff() <=
          1e-6 * (1.0 + exact.cwiseAbs().maxCoeff()));
    CHECK(s.objective == Approx(Objective(p, exact)).epsilon(1e-6));
    CHECK((p.A_eq * s.x - p.b_eq).cwiseAbs().maxCoeff() <= 1e-8);
    CheckKkt(p, s, solver.multipliers());
  }
}

TEST_CASE("ipopt: random feasible QPs satisfy KKT and match the active set",
          "[solvers][ipopt]") {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> eq(0, 20);
  std::uniform_int_distribution<int> in(0, 60);
  IpoptSolver solver{SolverOptions()};
  int with_active_rows = 0;
  for (int trial = 0; trial < 25; ++trial) {
    RandomQpSpec spec;
    spec.m_eq = eq(rng);
    spec.m_in = in(rng);
    spec.bounds = trial % 5 != 0;
    const QpProblem p = MakeRandomQp(spec, &rng);
    const QpSolution& s = solver.Solve(p);
    INFO("trial " << trial << ": m_eq " << spec.m_eq << " m_in "
                  << spec.m_in << " status " << ToString(s.status)
                  << " iterations " << s.iterations);
    REQUIRE(s.status == SolverStatus::kSolved);
    REQUIRE(s.x.size() == 35);
    CheckKkt(p, s, solver.multipliers());
    CHECK(s.objective == Approx(Objective(p, s.x)).epsilon(1e-12));
    const double exact = ActiveSetObjective(p, s.x, 1e-6);
    CHECK(s.objective == Approx(exact).epsilon(1e-6));
    if (spec.m_in > 0) {
      const Eigen::VectorXd cx = p.C * s.x;
      for (int i = 0; i < spec.m_in; ++i) {
        if (std::abs(cx(i) - p.l(i)) < 1e-6 || std::abs(cx(i) - p.u(i)) < 1e-6)
          ++with_active_rows;
      }
    }
  }
  // The gradients are large enough that inequality rows become active, so
  // the KKT check above exercises the inequality multipliers.
  CHECK(with_active_rows > 25);
}

TEST_CASE("ipopt: positive-semidefinite H (few task rows) solves",
          "[solvers][ipopt]") {
  std::mt19937 rng(4);
  IpoptSolver solver{SolverOptions()};
  for (double eps : {0.0, 1e-8}) {
    RandomQpSpec spec;
    spec.task_rows = 4;
    spec.eps = eps;
    spec.m_eq = 6;
    spec.m_in = 20;
    spec.bounds = true;  // keeps the problem bounded along null(H)
    const QpProblem p = MakeRandomQp(spec, &rng);
    const QpSolution& s = solver.Solve(p);
    INFO("eps " << eps << " status " << ToString(s.status));
    REQUIRE(s.status == SolverStatus::kSolved);
    CheckKkt(p, s, solver.multipliers());
  }
}

TEST_CASE("ipopt: changed data of the same sizes is picked up (ReOptimize)",
          "[solvers][ipopt]") {
  std::mt19937 rng(5);
  RandomQpSpec spec;
  spec.m_eq = 8;
  spec.m_in = 25;
  IpoptSolver reused{SolverOptions()};
  for (int trial = 0; trial < 4; ++trial) {
    // Every member changes, H and the Jacobians included: Ipopt's constant
    // Hessian and Jacobian caches must be refreshed per solve.
    const QpProblem p = MakeRandomQp(spec, &rng);
    const QpSolution s = reused.Solve(p);
    CHECK(reused.last_solve_reoptimized() == (trial > 0));
    IpoptSolver fresh{SolverOptions()};
    const QpSolution& f = fresh.Solve(p);
    REQUIRE(s.status == SolverStatus::kSolved);
    REQUIRE(f.status == SolverStatus::kSolved);
    CheckKkt(p, s, reused.multipliers());
    CHECK((s.x - f.x).cwiseAbs().maxCoeff() <= 1e-6);
    CHECK(s.objective == Approx(f.objective).epsilon(1e-6));
  }
}

TEST_CASE("ipopt: sizes may change between solves", "[solvers][ipopt]") {
  std::mt19937 rng(6);
  IpoptSolver solver{SolverOptions()};
  // {60, 0, 240}: a KKT system of 60 + 2 * 240 > ma27_slot::kMaxDimension
  // rows, which goes to MUMPS, and back to the dense solver after it.
  const int sizes[][3] = {{35, 10, 30}, {35, 0, 30}, {20, 5, 0},  {35, 10, 30},
                          {60, 0, 240}, {35, 10, 31}, {1, 0, 0}};
  for (const auto& sz : sizes) {
    RandomQpSpec spec;
    spec.n = sz[0];
    spec.m_eq = sz[1];
    spec.m_in = sz[2];
    const QpProblem p = MakeRandomQp(spec, &rng);
    const QpSolution& s = solver.Solve(p);
    INFO("n " << sz[0] << " m_eq " << sz[1] << " m_in " << sz[2]);
    CHECK_FALSE(solver.last_solve_reoptimized());
    REQUIRE(s.status == SolverStatus::kSolved);
    REQUIRE(s.x.size() == sz[0]);
    CheckKkt(p, s, solver.multipliers());
  }
}

TEST_CASE("ipopt: zero-row problems with bounds only", "[solvers][ipopt]") {
  // min 1/2 |x - c|^2 s.t. 0 <= x <= 1: x = clamp(c, 0, 1).
  QpProblem p;
  p.Resize(5, 0, 0);
  Eigen::VectorXd c(5);
  c << -2.0, 0.3, 0.7, 4.0, 1.5;
  p.H.setIdentity();
  p.g = -c;
  p.lb.setZero();
  p.ub.setOnes();
  IpoptSolver solver{SolverOptions()};
  const QpSolution& s = solver.Solve(p);
  REQUIRE(s.status == SolverStatus::kSolved);
  const Eigen::VectorXd expected = c.cwiseMax(0.0).cwiseMin(1.0);
  CHECK((s.x - expected).cwiseAbs().maxCoeff() <= 1e-6);
  CheckKkt(p, s, solver.multipliers());

  // Degenerate: the unconstrained optimum of x(4) lies on its bound (zero
  // multiplier). An interior point then stops about sqrt(tol) inside the
  // bound, so only the objective is tight.
  p.g(4) = -1.0;
  const QpSolution& d = solver.Solve(p);
  REQUIRE(d.status == SolverStatus::kSolved);
  Eigen::VectorXd degenerate_expected = expected;
  degenerate_expected(4) = 1.0;
  CHECK(std::abs(d.objective - Objective(p, degenerate_expected)) <= 1e-8);
  CHECK(std::abs(d.x(4) - 1.0) <= 1e-4);
}

TEST_CASE("ipopt: fixed variables (lb == ub) stay fixed", "[solvers][ipopt]") {
  std::mt19937 rng(7);
  RandomQpSpec spec;
  spec.m_eq = 3;
  spec.m_in = 10;
  Eigen::VectorXd x0;
  QpProblem p = MakeRandomQp(spec, &rng, &x0);
  for (int i : {0, 7, 20}) p.lb(i) = p.ub(i) = x0(i);
  IpoptSolver solver{SolverOptions()};
  const QpSolution& s = solver.Solve(p);
  REQUIRE(s.status == SolverStatus::kSolved);
  for (int i : {0, 7, 20}) CHECK(s.x(i) == x0(i));
  CheckKkt(p, s, solver.multipliers());
  // The fixed variables' multipliers are not all zero: x0 is not optimal.
  double fixed_multipliers = 0.0;
  for (int i : {0, 7, 20}) {
    fixed_multipliers += solver.multipliers().z_lower(i) +
                         solver.multipliers().z_upper(i);
  }
  CHECK(fixed_multipliers > 1e-3);
}

TEST_CASE("ipopt: C rows with l == u and free rows", "[solvers][ipopt]") {
  std::mt19937 rng(13);
  RandomQpSpec spec;
  spec.m_eq = 4;
  spec.m_in = 12;
  Eigen::VectorXd x0;
  QpProblem p = MakeRandomQp(spec, &rng, &x0);
  const Eigen::VectorXd cx0 = p.C * x0;
  p.l(0) = p.u(0) = cx0(0);  // an equality written as an inequality row
  p.l(1) = -kInf;            // a row with no bounds at all
  p.u(1) = kInf;
  IpoptSolver solver{SolverOptions()};
  const QpSolution& s = solver.Solve(p);
  REQUIRE(s.status == SolverStatus::kSolved);
  CheckKkt(p, s, solver.multipliers());
  CHECK(solver.multipliers().lambda_in(1) == Approx(0.0).margin(1e-9));
}

TEST_CASE("ipopt: a repeated (rank-deficient) equality row still solves",
          "[solvers][ipopt]") {
  // The stack compresses its optimality rows; this checks that a
  // consistent duplicate that slips through does not break the solve. With
  // MUMPS it needs the dependency detector (without it Ipopt takes many
  // iterations and stops far from the optimum); the dense solver, here
  // without the detector, reports the rank deficiency and Ipopt regularises.
  IpoptConfig config;
  config.linear_solver = GENERATE(IpoptConfig::LinearSolver::kDense,
                                  IpoptConfig::LinearSolver::kMumps);
  config.detect_dependent_equalities =
      config.linear_solver == IpoptConfig::LinearSolver::kMumps;
  std::mt19937 rng(14);
  RandomQpSpec spec;
  spec.m_eq = 6;
  spec.m_in = 15;
  QpProblem p = MakeRandomQp(spec, &rng);
  QpProblem dup = p;
  dup.A_eq.conservativeResize(7, Eigen::NoChange);
  dup.b_eq.conservativeResize(7);
  dup.A_eq.row(6) = p.A_eq.row(2);
  dup.b_eq(6) = p.b_eq(2);
  IpoptSolver solver{SolverOptions(), config};
  const QpSolution reference = solver.Solve(p);
  const QpSolution& s = solver.Solve(dup);
  REQUIRE(reference.status == SolverStatus::kSolved);
  INFO("linear solver " << static_cast<int>(config.linear_solver) << ", iterations "
                        << s.iterations << " objective " << s.objective << " reference "
                        << reference.objective);
  REQUIRE(s.status == SolverStatus::kSolved);
  CHECK((s.x - reference.x).cwiseAbs().maxCoeff() <= 1e-6);
  IpoptSolver fresh{SolverOptions(), config};  // cold, from x = 0
  const QpSolution& f = fresh.Solve(dup);
  REQUIRE(f.status == SolverStatus::kSolved);
  CHECK((f.x - reference.x).cwiseAbs().maxCoeff() <= 1e-6);
  CHECK(testing::PrimalViolation(dup, s.x) <= 1e-8);
}

TEST_CASE("ipopt: a repeated l == u row after solves without equalities is removed too",
          "[solvers][ipopt]") {
  // The dependency detector is only switched on for problems with equality
  // rows; this one has the sizes of the last, so it is re-optimised.
  std::mt19937 rng(15);
  RandomQpSpec spec;
  spec.m_eq = 0;
  spec.m_in = 15;
  Eigen::VectorXd x0;
  const QpProblem p = MakeRandomQp(spec, &rng, &x0);
  QpProblem dup = p;
  dup.C.row(14) = p.C.row(13);
  const double c13 = p.C.row(13).dot(x0);
  dup.l(13) = dup.u(13) = dup.l(14) = dup.u(14) = c13;
  // Both linear solvers: MUMPS needs the detector (see the test above).
  IpoptConfig config;
  config.linear_solver = GENERATE(IpoptConfig::LinearSolver::kDense,
                                  IpoptConfig::LinearSolver::kMumps);
  IpoptSolver solver{SolverOptions(), config};
  REQUIRE(solver.Solve(p).status == SolverStatus::kSolved);
  const QpSolution& s = solver.Solve(dup);
  CHECK(solver.last_solve_reoptimized());
  IpoptSolver fresh{SolverOptions(), config};
  const QpSolution& reference = fresh.Solve(dup);
  REQUIRE(reference.status == SolverStatus::kSolved);
  INFO("linear solver " << static_cast<int>(config.linear_solver) << ", iterations "
                        << s.iterations << ", fresh " << reference.iterations);
  REQUIRE(s.status == SolverStatus::kSolved);
  CHECK((s.x - reference.x).cwiseAbs().maxCoeff() <= 1e-6);
  CHECK(testing::PrimalViolation(dup, s.x) <= 1e-8);
}

TEST_CASE("ipopt: an infeasible row is detected and reported",
          "[solvers][ipopt]") {
  // 0 <= x <= 1 and row 2 asks x0 + x1 >= 5; rows 0, 1, 3 are satisfiable.
  QpProblem p;
  p.Resize(4, 0, 4);
  p.H.setIdentity();
  p.g.setConstant(-0.5);
  p.lb.setZero();
  p.ub.setOnes();
  p.C.setZero();
  p.C(0, 2) = 1.0;
  p.l(0) = 0.1;
  p.C(1, 3) = 1.0;
  p.u(1) = 0.9;
  p.C(2, 0) = p.C(2, 1) = 1.0;
  p.l(2) = 5.0;
  p.C(3, 0) = 1.0;
  p.C(3, 3) = -1.0;
  p.l(3) = -1.0;
  p.u(3) = 1.0;
  IpoptSolver solver{SolverOptions()};
  const QpSolution& s = solver.Solve(p);
  REQUIRE(s.status == SolverStatus::kInfeasible);
  CHECK(std::find(s.infeasible_rows.begin(), s.infeasible_rows.end(), 2) !=
        s.infeasible_rows.end());
  CHECK(std::find(s.infeasible_rows.begin(), s.infeasible_rows.end(), 0) ==
        s.infeasible_rows.end());
  CHECK(s.x.allFinite());
  // The solver recovers: a feasible problem next is solved.
  p.l(2) = 0.5;
  const QpSolution& again = solver.Solve(p);
  CHECK(again.status == SolverStatus::kSolved);
  CHECK(again.infeasible_rows.empty());
}

TEST_CASE("ipopt: warm start repeats the solution in no more iterations",
          "[solvers][ipopt]") {
  std::mt19937 rng(8);
  RandomQpSpec spec;
  spec.m_eq = 20;
  spec.m_in = 35;
  QpProblem p = MakeRandomQp(spec, &rng);
  IpoptSolver solver{SolverOptions()};
  const QpSolution first = solver.Solve(p);
  REQUIRE(first.status == SolverStatus::kSolved);
  const QpSolution second = solver.Solve(p);
  REQUIRE(second.status == SolverStatus::kSolved);
  CHECK(solver.last_solve_reoptimized());
  CHECK((second.x - first.x).cwiseAbs().maxCoeff() <= 1e-6);
  CHECK(second.iterations <= first.iterations);

  // A slightly perturbed problem (the next tick) solves and is optimal.
  std::normal_distribution<double> normal(0.0, 1e-3);
  for (int i = 0; i < p.g.size(); ++i) p.g(i) += normal(rng);
  const QpSolution& third = solver.Solve(p);
  REQUIRE(third.status == SolverStatus::kSolved);
  CheckKkt(p, third, solver.multipliers());
}

TEST_CASE("ipopt: cold start gives the same answer as warm start",
          "[solvers][ipopt]") {
  std::mt19937 rng(9);
  RandomQpSpec spec;
  spec.m_eq = 10;
  spec.m_in = 30;
  const QpProblem p = MakeRandomQp(spec, &rng);
  SolverOptions cold_options;
  cold_options.warm_start = false;
  IpoptSolver cold(cold_options);
  IpoptSolver warm{SolverOptions()};
  const QpSolution c1 = cold.Solve(p);
  const QpSolution c2 = cold.Solve(p);
  warm.Solve(p);
  const QpSolution w2 = warm.Solve(p);
  REQUIRE(c2.status == SolverStatus::kSolved);
  REQUIRE(w2.status == SolverStatus::kSolved);
  CHECK(c2.iterations == c1.iterations);  // no memory of the last point
  CHECK((c2.x - w2.x).cwiseAbs().maxCoeff() <= 1e-6);
}

TEST_CASE("ipopt: prints nothing", "[solvers][ipopt]") {
  std::mt19937 rng(10);
  RandomQpSpec spec;
  Eigen::VectorXd x0;
  const QpProblem p = MakeRandomQp(spec, &rng, &x0);
  QpProblem infeasible;
  infeasible.Resize(2, 0, 1);
  infeasible.H.setIdentity();
  infeasible.lb.setZero();
  infeasible.ub.setOnes();
  infeasible.C << 1.0, 1.0;
  infeasible.l(0) = 5.0;
  QpProblem bad = p;
  bad.lb(0) = 1.0;
  bad.ub(0) = -1.0;  // inconsistent bounds: Ipopt rejects the problem
  QpProblem dependent = p;  // row 1 repeated: the dependency detector acts
  dependent.Resize(p.num_variables(), 2, 0);
  dependent.H = p.H;
  dependent.g = p.g;
  dependent.A_eq.row(0) = p.C.row(0);
  dependent.A_eq.row(1) = p.C.row(0);
  dependent.b_eq.setConstant(p.C.row(0).dot(x0));
  SolverStatus statuses[4];
  const std::string out = CaptureOutput([&] {
    IpoptSolver solver{SolverOptions()};
    statuses[0] = solver.Solve(p).status;
    statuses[1] = solver.Solve(infeasible).status;
    statuses[2] = solver.Solve(bad).status;
    statuses[3] = solver.Solve(dependent).status;
    solver.Solve(p);
  });
  CHECK(out.empty());
  INFO(out);
  CHECK(statuses[0] == SolverStatus::kSolved);
  CHECK(statuses[1] == SolverStatus::kInfeasible);
  CHECK(statuses[2] == SolverStatus::kNumericalError);
  CHECK(statuses[3] == SolverStatus::kSolved);
}

TEST_CASE("ipopt: iteration limit gives kMaxIterations", "[solvers][ipopt]") {
  std::mt19937 rng(11);
  RandomQpSpec spec;
  spec.m_eq = 10;
  spec.m_in = 40;
  const QpProblem p = MakeRandomQp(spec, &rng);
  SolverOptions options;
  options.max_iterations = 1;
  IpoptSolver solver(options);
  const QpSolution& s = solver.Solve(p);
  CHECK(s.status == SolverStatus::kMaxIterations);
  CHECK(s.iterations == 1);
  CHECK(s.x.allFinite());
}

TEST_CASE("ipopt: non-finite data gives kNumericalError and a finite x",
          "[solvers][ipopt]") {
  std::mt19937 rng(12);
  RandomQpSpec spec;
  spec.m_eq = 5;
  spec.m_in = 10;
  QpProblem p = MakeRandomQp(spec, &rng);
  const double h33 = p.H(3, 3);
  p.H(3, 3) = std::numeric_limits<double>::quiet_NaN();
  IpoptSolver solver{SolverOptions()};
  const QpSolution& s = solver.Solve(p);
  CHECK(s.status == SolverStatus::kNumericalError);
  REQUIRE(s.x.size() == 35);
  CHECK(s.x.allFinite());
  CHECK(s.x.isZero(0.0));
  // Recovers on good data.
  p.H(3, 3) = h33;
  CHECK(solver.Solve(p).status == SolverStatus::kSolved);
}

TEST_CASE("ipopt: inconsistent sizes throw", "[solvers][ipopt]") {
  QpProblem p;
  p.Resize(3, 1, 1);
  p.g.resize(2);
  IpoptSolver solver{SolverOptions()};
  CHECK_THROWS_AS(solver.Solve(p), std::invalid_argument);
}

}  // namespace
}  // namespace wbc::controllers
