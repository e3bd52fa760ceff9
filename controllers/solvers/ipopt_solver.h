#pragma once
// The `ipopt` back-end: each stack level is an Ipopt NLP (interior point;
// KKT systems solved by this project's dense LDL^T in Ipopt's MA27 slot, or
// by MUMPS). Ipopt stays an implementation detail: this header does not
// include it.

#include <memory>

#include <Eigen/Core>

#include "controllers/solvers/qp_problem.h"
#include "controllers/solvers/qp_solver.h"

namespace wbc::controllers {

// Ipopt-specific switches, kept apart from SolverOptions because the other
// back-ends have nothing like them. The stack file does not expose them: the
// daemon runs the defaults, whose reasons controllers/solvers/README.md
// gives; tests and ipopt_solver_bench set the others.
struct IpoptConfig {
  // Mehrotra's predictor-corrector ("mehrotra_algorithm yes"), which the
  // Ipopt manual recommends for convex QPs.
  bool mehrotra = false;
  // Reuse Ipopt's algorithm objects (ReOptimizeTNLP) when n, m_eq and m_in
  // are unchanged since the last solve; otherwise rebuild them (OptimizeTNLP).
  bool reoptimize = true;
  // Let Ipopt remove linearly dependent equality rows (A_eq rows and C rows
  // with l == u) before each solve that has such rows ("dependency_detector
  // mumps"): one extra factorisation per solve, against slow and inaccurate
  // solves when the rows are dependent (with MUMPS; the dense solver copes).
  bool detect_dependent_equalities = true;
  // The linear solver of Ipopt's KKT systems. kDense: dense_ldlt.h through
  // Ipopt's MA27 slot (ipopt_ma27_slot.h), for systems of up to
  // ma27_slot::kMaxDimension rows (n + m_eq + 2 m_in); larger ones, and
  // kMumps always, go to MUMPS, the solver Debian's Ipopt is built with.
  enum class LinearSolver { kDense, kMumps };
  LinearSolver linear_solver = LinearSolver::kDense;
};

// The multipliers at the returned point are in QpMultipliers' convention
// (qp_problem.h). Fixed variables (lb(i) == ub(i)) are removed from the NLP
// by Ipopt; their z entries are recovered from the stationarity equation.

// Solves a QpProblem with Ipopt, one instance per stack level, reused every
// tick.
//
// The NLP is   min 1/2 x^T H x + g^T x
//              s.t. [A_eq; C] x in [[b_eq; l], [b_eq; u]],  lb <= x <= ub,
// with a dense constraint Jacobian and the dense lower triangle of H as
// sparsity, all declared constant ("jac_c_constant", "jac_d_constant",
// "hessian_constant"). Infinite bounds are passed as +-1e20 (Ipopt treats
// |bound| >= 1e19 as absent). The IpoptApplication is made and initialised
// once, with a console-less journalist, so Ipopt prints nothing.
//
// Warm start (SolverOptions::warm_start): the next solve starts from the last
// returned x, and, when n, m_eq and m_in are unchanged, from its multipliers
// too ("warm_start_init_point yes").
//
// Status: Solve_Succeeded, Solved_To_Acceptable_Level and Feasible_Point_Found
// (a square problem, n free variables fixed by n equalities) -> kSolved;
// Infeasible_Problem_Detected -> kInfeasible; Maximum_Iterations_Exceeded ->
// kMaxIterations; anything else -> kNumericalError. A returned point with a
// non-finite entry is kNumericalError too, and every kNumericalError returns
// x = 0 (finite, defined) and drops the warm start. kMaxIterations returns
// Ipopt's last iterate.
//
// infeasible_rows on kInfeasible: the rows i of C violated at Ipopt's returned
// point, max(l(i) - C_i x, C_i x - u(i)) > 1e-6 * max(1, |violated bound|);
// if no row is violated that way, the rows whose |lambda_in(i)| is at least
// half the largest |lambda_in| (when that is > 0). Ascending order.
//
// Not real-time: Ipopt allocates inside every solve.
class IpoptSolver final : public QpSolver {
 public:
  // Throws std::invalid_argument if options.max_iterations <= 0 or
  // options.tolerance <= 0, or std::runtime_error if Ipopt cannot be
  // initialised.
  explicit IpoptSolver(const SolverOptions& options,
                       const IpoptConfig& config = IpoptConfig());
  ~IpoptSolver() override;
  IpoptSolver(const IpoptSolver&) = delete;
  IpoptSolver& operator=(const IpoptSolver&) = delete;

  // Preconditions: the sizes of `problem` agree (H n x n, g n, A_eq m_eq x n,
  // b_eq m_eq, C m_in x n, l and u m_in, lb and ub n) and H is symmetric;
  // throws std::invalid_argument otherwise. Bounds with lb > ub or l > u give
  // kNumericalError (Ipopt rejects them).
  const QpSolution& Solve(const QpProblem& problem) override;
  const char* name() const override { return "ipopt"; }

  // The multipliers of the last Solve (sizes of that problem).
  const QpMultipliers& multipliers() const;
  // True if the last Solve reused Ipopt's algorithm objects (ReOptimizeTNLP).
  bool last_solve_reoptimized() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wbc::controllers
