#pragma once
// The `active-set` back-end: a dense dual active-set QP solver of the
// Goldfarb-Idnani family for the real-time loop. Eigen only; no allocation
// once the sizes of the problem are known.

#include <vector>

#include <Eigen/Core>

#include "controllers/solvers/qp_problem.h"
#include "controllers/solvers/qp_solver.h"

namespace wbc::controllers {

// Numerical switches of the active-set back-end, kept apart from
// SolverOptions because the other back-ends have nothing like them.
struct ActiveSetConfig {
  // A constraint whose normal n is (almost) a combination of the active
  // normals, |J2^T n| <= dependency_tolerance * |J^T n| in the metric of H,
  // is treated as linearly dependent: not added to the factorisation. In
  // (0, 1); the default is far above the rounding noise of dependent rows
  // (1e-15 .. 1e-13) and far below any real angle between constraints.
  double dependency_tolerance = 1e-10;
  // A violated constraint that is dependent on the active set, with no
  // active inequality to give up (the infeasibility case), but violated by
  // at most degenerate_tolerance * max(1, |b|), is taken as satisfied and
  // left out (degenerate vertex: the stack's lower levels meet the higher
  // levels' active constraints again, through rounding), and checked again
  // at the end: kInfeasible if it is then violated by more. >= 0; 0
  // reports every such case as kInfeasible.
  double degenerate_tolerance = 1e-6;
  // H is regularised (H + delta I) when a Cholesky pivot falls below
  // min_pivot_ratio * max(1, max_i H_ii), i.e. when H is singular or its
  // condition number exceeds about 1 / min_pivot_ratio. In (0, 1).
  double min_pivot_ratio = 1e-12;
  // The first delta tried, relative to max(1, max_i H_ii); multiplied by 100
  // up to 8 times until the factorisation succeeds. > 0.
  double regularisation = 1e-10;
};

// Solves a QpProblem with the dual active-set method of Goldfarb and Idnani
// ("A numerically stable dual method for solving strictly convex quadratic
// programs", Math. Programming 27, 1983), one instance per stack level,
// reused every tick.
//
// Every constraint is written as n^T x >= b (an equality as n^T x = b): an
// A_eq row; the lower side of a C row (n = C_i, b = l_i) or its upper side
// (n = -C_i, b = -u_i), never both at once; the lower side of a bound
// (n = e_i, b = lb_i) or its upper side (n = -e_i, b = -ub_i). Bounds are
// never formed as dense rows: J^T e_i is row i of J and e_i^T x is x_i.
//
// Method: H = L L^T (regularised when needed, see ActiveSetConfig), J =
// L^-T, x = -H^-1 g, no constraint active. The active normals N are kept in
// the factored form  J^T N = [R; 0]  (R upper triangular, J = L^-T Q with Q
// orthogonal) and updated when a constraint is added (one Householder
// reflection of J2) or dropped (Givens rotations restoring R). For a constraint p with d = J^T n_p = [d1; d2]:
//   z = J2 d2      the primal step direction (J2: columns q.. of J),
//   r = R^-1 d1    the change of the active multipliers per unit of u_p.
// A step of length t moves x += t z, u -= t r, u_p += t; the full step
// t2 = -s_p / |d2|^2 (s_p = n_p^T x - b_p) makes p active; the partial step
// t1 = min over active inequalities with r_j > 0 of u_j / r_j drops the
// blocking one first. The dual objective rises at every step, so the method
// terminates; the iterate is always the minimum of the objective over its
// active set with multipliers u >= 0 (the inequalities), and the first
// primal-feasible iterate is the optimum. Before it is accepted, x and u get
// one step of iterative refinement on the KKT system of the active set
// (x = x0 + ... cancels when H is nearly singular), and the constraints are
// checked again.
//
// Order: the equalities are added first (with free-signed multipliers) and
// never dropped. An equality row dependent on the earlier ones is dropped
// from the factorisation; it must then hold at the final point
// (|n^T x - b| <= tolerance * max(1, |b|)), otherwise the problem is
// kInfeasible (checked at the end, where x is of the solution's size, not at
// the equality minimum, which can be huge for a nearly singular H). Then, on a warm start, the previous solve's active
// inequalities (see below), then the most violated constraint (violation
// scaled by |n|) one at a time until none is violated by more than
// tolerance * max(1, |b|) (SolverOptions::tolerance).
//
// Warm start (SolverOptions::warm_start): when n, m_eq and m_in are
// unchanged since the last kSolved or kMaxIterations solve, that solve's
// active inequalities are added right after the equalities, skipping those
// whose side is now infinite and those now dependent; x and u are then
// computed for that set directly from the factors, and while some
// inequality multiplier is negative (below -tolerance times the largest
// multiplier) the most negative one is dropped and x, u recomputed. What
// remains is a valid start for the dual method (multipliers >= 0), so the
// answer is that of a cold start; only the work changes. Any other case is a
// cold start.
//
// Status:
//   kSolved         no constraint violated beyond the tolerance (a
//                   degenerate one left out: beyond degenerate_tolerance).
//   kInfeasible     l_i > u_i, lb_i > ub_i, inconsistent dependent equality
//                   rows, or a violated constraint p that cannot be added:
//                   n_p is a combination of the active normals in which no
//                   active inequality can be given up (no r_j > 0). The
//                   certificate: p and the active constraints with a nonzero
//                   coefficient in that combination (equalities: r_j != 0,
//                   inequalities: -r_j > 0, the dual step direction), which
//                   together imply 0 >= -s_p > 0. They are reported as
//                   infeasible_rows (rows of C), infeasible_bounds (variable
//                   indices) and infeasible_equalities (rows of A_eq), each
//                   ascending. x is the last iterate.
//   kMaxIterations  SolverOptions::max_iterations steps of the dual loop
//                   (each a partial or full step) without reaching the
//                   optimum; x is the last iterate (not primal feasible).
//   kNumericalError H could not be factored even regularised, or x is not
//                   finite; x = 0. The warm start is dropped.
// iterations counts the steps of the dual loop plus the constraints dropped
// in the warm start; adding the equalities and the warm set is not counted,
// so a warm solve of an unchanged problem reports 0.
//
// Allocation: Solve allocates only when the sizes differ from the last call
// (or on the first call); then it allocates nothing.
//
// Cost per solve (n variables, q active): the Cholesky and J = L^-T, n^3/2
// flops (nc^3/2 when only nc variables are coupled by off-diagonal entries
// of H: the others are factored alone, e.g. the arms at a level of feet
// contacts); each added constraint (the equalities and the warm set too) about
// 4 n (n - q) for the Householder update of J plus n^2 for J^T n; a dropped
// one 6 n per rotation; C x once per added constraint (m_in n). A warm start
// saves the dual iterations but still rebuilds the factors of the whole
// active set (H and the normals change every tick), so the solve is
// O(n^3) whatever the start (active_set_solver_bench times it on the
// stack's sizes).
//
// Numerics: x = x0 + J1 R^-T (b_A - N^T x0) cancels when H is nearly
// singular (|x0| ~ |g| / lambda_min); the refinement step fixes the active
// constraints' residuals, but the dual loop's choices are made on the
// unrefined iterate, so for cond(H) beyond ~1e10 results degrade.
//
// The equalities and bounds are given no special structure beyond what is
// said above: bounds cost like general rows in the factor updates (J^T e_i
// is free, the Householder update is not).
class ActiveSetSolver final : public QpSolver {
 public:
  // Throws std::invalid_argument if options.max_iterations <= 0,
  // options.tolerance <= 0 or a config value is outside its range.
  explicit ActiveSetSolver(const SolverOptions& options,
                           const ActiveSetConfig& config = ActiveSetConfig());

  // Preconditions: the sizes of `problem` agree (H n x n, g n, A_eq m_eq x n,
  // b_eq m_eq, C m_in x n, l and u m_in, lb and ub n) and H is symmetric
  // (only its lower triangle is read); throws std::invalid_argument
  // otherwise (the only throw).
  const QpSolution& Solve(const QpProblem& problem) override;
  const char* name() const override { return "active-set"; }
  // Sizes every work array for (n, m_eq, m_in); drops the warm start when
  // they differ from the last call's. No allocation when they are the same.
  void Reserve(int n, int m_eq, int m_in) override { Resize(n, m_eq, m_in); }

  // The multipliers of the last Solve (qp_problem.h's convention; sizes of
  // that problem; meaningful for kSolved; dependent, dropped equality rows
  // get 0).
  const QpMultipliers& multipliers() const { return multipliers_; }
  // The delta added to the diagonal of H in the last Solve (0: none).
  double last_regularisation() const { return regularisation_; }
  // True if the last Solve started from the previous active set.
  bool last_solve_warm() const { return last_warm_; }
  // Number of active constraints at the end of the last Solve (equalities
  // included).
  int active_set_size() const { return q_; }

 private:
  // Constraint ids: [0, m_eq) rows of A_eq, [m_eq, m_eq + m_in) rows of C,
  // [m_eq + m_in, m_eq + m_in + n) bounds; with a side +1 (lower or
  // equality) or -1 (upper).
  void Resize(int n, int m_eq, int m_in);
  bool Factorize(const QpProblem& p);
  double NormalDot(int id, int side, const Eigen::VectorXd& v) const;
  double Rhs(const QpProblem& p, int id, int side) const;
  void ComputeD(int id, int side);
  void ComputeStep();
  bool AddToFactor(int id, int side, double multiplier);
  void DropFromFactor(int position);
  void ComputeActiveMinimum(const QpProblem& p);
  void Refine(const QpProblem& p);
  void SetActiveSide(int id, int side);
  void ReportCertificate(int id, double threshold);
  void FillMultipliers();
  void Finish(const QpProblem& p, SolverStatus status);

  // The steps of Solve.
  struct Violation {
    int id = -1;  // -1: none
    int side = 0;
    double scaled_slack = 0.0;
  };
  enum class StepResult { kActive, kLeftOut, kInfeasible, kMaxIterations, kNumericalError };
  void ClearActiveSet();
  bool ReportContradictoryBounds(const QpProblem& p);
  void StoreNormals(const QpProblem& p);
  void StartActiveSet(const QpProblem& p, bool warm);
  Violation MostViolated(const QpProblem& p);
  int FirstUnsatisfiedSetAside(const QpProblem& p, int* side) const;
  StepResult StepUntilActive(const QpProblem& p, int id, int side);
  void FinishInfeasible(const QpProblem& p, int id);

  SolverOptions options_;
  ActiveSetConfig config_;
  QpSolution solution_;
  QpMultipliers multipliers_;
  double regularisation_ = 0.0;
  bool last_warm_ = false;

  int n_ = -1, m_eq_ = -1, m_in_ = -1;
  Eigen::MatrixXd L_;       // (n x n) Cholesky factor, lower
  Eigen::MatrixXd J_;       // (n x n) L^-T Q
  Eigen::MatrixXd R_;       // (n x n) upper triangular, top-left q x q used
  Eigen::MatrixXd At_;      // (n x m_eq) A_eq^T, contiguous normals
  Eigen::MatrixXd Ct_;      // (n x m_in) C^T, contiguous normals
  Eigen::VectorXd c_norm_;  // (m_in) |C_i|
  Eigen::VectorXd x_;       // (n) current iterate
  Eigen::VectorXd x0_;      // (n) unconstrained minimum
  Eigen::VectorXd cx_;      // (m_in) C x
  Eigen::VectorXd d_, z_, r_, w_;  // (n) work
  Eigen::VectorXd u_;       // (n) multipliers of the active set, in order
  Eigen::VectorXd hx_;      // (n) work for the objective
  std::vector<int> active_id_, active_side_;  // (n) the active set, in order
  // (<= n) the variables H couples to others / to none (Factorize).
  std::vector<int> coupled_, isolated_;
  int q_ = 0;               // active set size
  int q_eq_ = 0;            // how many of them are equalities (the first)
  // (m_in) / (n): 0 inactive, +1 lower, -1 upper active, 2 left out.
  std::vector<int> row_side_;
  std::vector<int> bound_side_;
  std::vector<int> dependent_eq_;  // equality rows dropped as dependent
  // Degenerate constraints left out (ActiveSetConfig::degenerate_tolerance).
  std::vector<int> left_out_id_, left_out_side_;
  // The active inequalities of the last kSolved / kMaxIterations solve.
  std::vector<int> warm_id_, warm_side_;
  bool warm_valid_ = false;
};

}  // namespace wbc::controllers
