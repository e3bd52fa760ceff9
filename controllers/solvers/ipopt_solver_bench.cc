// Hand-run benchmark of the ipopt back-end on a squat-stack-sized QP
// (n = 35, 20 equalities, 35 two-sided inequality rows, bounds): time per
// solve for the first solve and for a sequence of warm-started "ticks" whose
// data drift slowly, for each combination of mehrotra_algorithm,
// ReOptimizeTNLP and warm start, plus two rows without the dependency
// detector. Not a test: it asserts nothing about time. Times are this
// thread's CPU time (CLOCK_THREAD_CPUTIME_ID).
// Build: cmake --build <dir> --target ipopt_solver_bench.

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "controllers/solvers/ipopt_solver.h"

namespace {

using wbc::controllers::IpoptConfig;
using wbc::controllers::IpoptSolver;
using wbc::controllers::QpProblem;
using wbc::controllers::QpSolution;
using wbc::controllers::SolverOptions;
using wbc::controllers::SolverStatus;
using wbc::controllers::ToString;

constexpr int kN = 35, kMeq = 20, kMin = 35, kTicks = 100, kRuns = 5;

// A sequence of kTicks problems: a random strictly convex QP feasible at x0,
// whose x0, g, H and C drift by small random steps per tick.
std::vector<QpProblem> MakeTicks(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto randn = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = normal(rng);
    return m;
  };
  const Eigen::MatrixXd J = randn(kN, kN);
  Eigen::MatrixXd H = J.transpose() * J + 1e-3 * Eigen::MatrixXd::Identity(kN, kN);
  Eigen::VectorXd g = 10.0 * randn(kN, 1);
  Eigen::VectorXd x0 = randn(kN, 1);
  const Eigen::MatrixXd A = randn(kMeq, kN);
  Eigen::MatrixXd C = randn(kMin, kN);
  const Eigen::VectorXd cx0 = C * x0;
  const Eigen::VectorXd l = cx0.array() - 0.5, u = cx0.array() + 0.5;
  std::vector<QpProblem> ticks(kTicks);
  for (int t = 0; t < kTicks; ++t) {
    QpProblem& p = ticks[t];
    p.Resize(kN, kMeq, kMin);
    p.H = H;
    p.g = g;
    p.A_eq = A;
    p.b_eq = A * x0;
    p.C = C;
    p.l = l;
    p.u = u;
    p.lb.setConstant(-2.5);
    p.ub.setConstant(2.5);
    const Eigen::MatrixXd dJ = 1e-3 * randn(kN, kN);
    H += 0.5 * (dJ + dJ.transpose()) * 1e-1;
    g += 1e-2 * randn(kN, 1);
    x0 += 1e-3 * randn(kN, 1);
    C += 1e-4 * randn(kMin, kN);
  }
  return ticks;
}

// CPU time of this thread: robust against other processes sharing the cores.
double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main() {
  const std::vector<QpProblem> ticks = MakeTicks(42);
  // Reference: each tick solved by its own fresh solver, default settings.
  std::vector<Eigen::VectorXd> reference;
  for (const QpProblem& p : ticks) {
    IpoptSolver fresh{SolverOptions()};
    reference.push_back(fresh.Solve(p).x);
  }
  std::printf("n=%d m_eq=%d m_in=%d (two-sided), %d ticks x %d runs, tol 1e-9\n",
              kN, kMeq, kMin, kTicks, kRuns);
  std::fflush(stdout);
  // The last tick made infeasible: row 0 of C asks for more than the bounds
  // allow.
  QpProblem infeasible = ticks.back();
  infeasible.l(0) = infeasible.C.row(0).cwiseAbs().sum() * 2.5 + 1.0;
  infeasible.u(0) = infeasible.l(0) + 1.0;
  std::printf("%-9s %-10s %-5s %-5s | %10s %5s | %12s %13s %5s | %8s %8s | %s\n",
              "mehrotra", "reoptimize", "warm", "depdet", "first[ms]", "iter",
              "tick med[ms]", "tick mean[ms]", "iter", "solved", "max|dx|",
              "infeasible tick: status (iter)");
  struct Row {
    bool mehrotra, reoptimize, warm, detector;
  };
  std::vector<Row> rows;
  for (bool mehrotra : {false, true})
    for (bool reoptimize : {false, true})
      for (bool warm : {false, true})
        rows.push_back({mehrotra, reoptimize, warm, true});
  rows.push_back({false, true, false, false});
  rows.push_back({false, true, true, false});
  for (const Row& row : rows) {
    const bool mehrotra = row.mehrotra, reoptimize = row.reoptimize,
               warm = row.warm;
    {
      {
        IpoptConfig config;
        config.mehrotra = mehrotra;
        config.reoptimize = reoptimize;
        config.detect_dependent_equalities = row.detector;
        SolverOptions options;
        options.warm_start = warm;
        std::vector<double> first_ms, tick_ms;
        double first_iters = 0, tick_iters = 0, max_dx = 0;
        int solved = 0, total = 0;
        for (int run = 0; run < kRuns; ++run) {
          IpoptSolver solver(options, config);
          for (int t = 0; t < kTicks; ++t) {
            const double t0 = ThreadCpuMs();
            const QpSolution& s = solver.Solve(ticks[t]);
            const double ms = ThreadCpuMs() - t0;
            if (t == 0) {
              first_ms.push_back(ms);
              first_iters += s.iterations;
            } else {
              tick_ms.push_back(ms);
              tick_iters += s.iterations;
            }
            ++total;
            if (s.status == SolverStatus::kSolved) ++solved;
            max_dx = std::max(max_dx,
                              (s.x - reference[t]).cwiseAbs().maxCoeff());
          }
        }
        IpoptSolver solver(options, config);
        solver.Solve(ticks.back());
        const QpSolution& bad = solver.Solve(infeasible);
        double mean = 0;
        for (double v : tick_ms) mean += v;
        mean /= tick_ms.size();
        std::printf("%-9s %-10s %-5s %-5s | %10.2f %5.1f | %12.2f %13.2f %5.1f | "
                    "%4d/%-4d %8.1e | %s (%d)\n",
                    mehrotra ? "yes" : "no", reoptimize ? "yes" : "no",
                    warm ? "yes" : "no", row.detector ? "yes" : "no",
                    Median(first_ms),
                    first_iters / kRuns, Median(tick_ms), mean,
                    tick_iters / tick_ms.size(), solved, total, max_dx,
                    ToString(bad.status), bad.iterations);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
