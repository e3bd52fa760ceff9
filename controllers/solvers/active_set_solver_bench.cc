// Hand-run benchmark of the active-set back-end on a torque-level-sized QP
// (n = 35, 12 equalities, 29 two-sided rows like the torque rows, bounds on
// the 29 joint variables): time per solve over sequences of slowly drifting
// "ticks", warm-started and cold, for narrow and wide constraint slacks (more
// or fewer active constraints) and two ranks of the task matrix. Not a test:
// it asserts nothing about time. Times are this thread's CPU time
// (CLOCK_THREAD_CPUTIME_ID), so other processes on the machine do not show.
// Build: cmake --build <dir> --target active_set_solver_bench.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "controllers/solvers/active_set_solver.h"

namespace {

using wbc::controllers::ActiveSetSolver;
using wbc::controllers::QpProblem;
using wbc::controllers::QpSolution;
using wbc::controllers::SolverOptions;
using wbc::controllers::SolverStatus;
using wbc::controllers::ToString;

constexpr int kN = 35, kMeq = 12, kMin = 29, kTicks = 1000, kSequences = 20;

double ThreadMicros() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * ts.tv_sec + 1e-3 * ts.tv_nsec;
}

// A problem feasible at a random x0: H = T^T T + 1e-6 I (the stack's
// regularisation) with T (task_rows x n), g = -T^T b (a least-squares task),
// slacks of the rows and bounds uniform in [slack_min, slack_max].
QpProblem MakeProblem(std::mt19937* rng, int task_rows, double slack_min,
                      double slack_max) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> slack(slack_min, slack_max);
  auto randn = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = normal(*rng);
    return m;
  };
  QpProblem p;
  p.Resize(kN, kMeq, kMin);
  const Eigen::MatrixXd T = randn(task_rows, kN);
  p.H = T.transpose() * T + 1e-6 * Eigen::MatrixXd::Identity(kN, kN);
  p.g = -T.transpose() * (5.0 * randn(task_rows, 1));
  const Eigen::VectorXd x0 = randn(kN, 1);
  p.A_eq = randn(kMeq, kN);
  p.b_eq = p.A_eq * x0;
  p.C = randn(kMin, kN);
  const Eigen::VectorXd cx0 = p.C * x0;
  for (int i = 0; i < kMin; ++i) {
    p.l(i) = cx0(i) - slack(*rng);
    p.u(i) = cx0(i) + slack(*rng);
  }
  for (int i = kN - 29; i < kN; ++i) {
    p.lb(i) = x0(i) - slack(*rng);
    p.ub(i) = x0(i) + slack(*rng);
  }
  return p;
}

// p = base moved at tick (element by element, no allocation).
void Drift(const QpProblem& base, int tick, QpProblem* p) {
  for (int i = 0; i < kN; ++i) p->g(i) = base.g(i) + 2.0 * std::sin(0.01 * tick + i);
  for (int i = 0; i < kMin; ++i) {
    const double shift = 0.01 * std::sin(0.05 * tick + 3 * i);
    p->l(i) = base.l(i) + shift;
    p->u(i) = base.u(i) + shift;
  }
  for (int i = 0; i < kMeq; ++i) {
    p->b_eq(i) = base.b_eq(i) + 0.01 * std::cos(0.01 * tick + i);
  }
}

template <typename T>
T Percentile(std::vector<T> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

}  // namespace

int main() {
  std::printf("n = %d, m_eq = %d, m_in = %d two-sided, 29 bounded variables; "
              "%d sequences x %d ticks (first tick of each not counted)\n",
              kN, kMeq, kMin, kSequences, kTicks);
  for (const bool wide : {false, true}) {
    for (const int task_rows : {20, 40}) {
      for (const bool warm : {true, false}) {
        std::mt19937 rng(17);
        std::vector<double> times;
        std::vector<int> iterations, active;
        int failures = 0;
        for (int sequence = 0; sequence < kSequences; ++sequence) {
          const QpProblem base = MakeProblem(&rng, task_rows, wide ? 0.5 : 0.05,
                                             wide ? 3.0 : 1.0);
          QpProblem p = base;
          SolverOptions options;
          options.back_end = "active-set";
          options.warm_start = warm;
          options.max_iterations = 1000;
          ActiveSetSolver solver(options);
          for (int tick = 0; tick < kTicks; ++tick) {
            Drift(base, tick, &p);
            const double t0 = ThreadMicros();
            const QpSolution& s = solver.Solve(p);
            const double t1 = ThreadMicros();
            if (s.status != SolverStatus::kSolved) {
              ++failures;
              continue;
            }
            if (tick == 0) continue;
            times.push_back(t1 - t0);
            iterations.push_back(s.iterations);
            active.push_back(solver.active_set_size());
          }
        }
        std::printf(
            "%s slacks, task rows %d, %s: median %6.1f us, p99 %6.1f us; "
            "iterations median %d, p99 %d; active (12 eq incl.) median %d; "
            "not solved %d\n",
            wide ? "wide  " : "narrow", task_rows, warm ? "warm" : "cold",
            Percentile(times, 0.5), Percentile(times, 0.99),
            Percentile(iterations, 0.5), Percentile(iterations, 0.99),
            Percentile(active, 0.5), failures);
      }
    }
  }
  return 0;
}
