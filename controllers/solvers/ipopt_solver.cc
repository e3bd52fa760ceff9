#include "controllers/solvers/ipopt_solver.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "controllers/solvers/ipopt_ma27_slot.h"

namespace wbc::controllers {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt treats bounds at or beyond +-nlp_{lower,upper}_bound_inf (1e19) as
// absent; infinite bounds are passed as this.
constexpr double kIpoptInfinity = 1e20;

double ToIpoptBound(double bound) {
  return std::clamp(bound, -kIpoptInfinity, kIpoptInfinity);
}

// The TNLP view of a QpProblem. The problem pointer is set for the duration
// of one Optimize/ReOptimize call; the result and the warm start live here.
//   x (n), g(x) = [A_eq x; C x] (m_eq + m_in), Jacobian dense row-major,
//   Hessian: the lower triangle of H, row-major.
class QpTnlp final : public Ipopt::TNLP {
 public:
  void set_problem(const QpProblem* problem) { problem_ = problem; }
  // use_x: start from x_ of the last solve (else from 0 clamped to bounds).
  void set_start(bool use_x) { start_from_last_x_ = use_x; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_->num_variables();
    m = problem_->num_equalities() + problem_->num_inequalities();
    nnz_jac_g = m * n;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m,
                       Number* g_l, Number* g_u) override {
    const QpProblem& p = *problem_;
    for (Index i = 0; i < n; ++i) {
      x_l[i] = ToIpoptBound(p.lb(i));
      x_u[i] = ToIpoptBound(p.ub(i));
    }
    const Index m_eq = p.num_equalities();
    for (Index i = 0; i < m_eq; ++i) {
      g_l[i] = g_u[i] = p.b_eq(i);
    }
    for (Index i = 0; i < p.num_inequalities(); ++i) {
      g_l[m_eq + i] = ToIpoptBound(p.l(i));
      g_u[m_eq + i] = ToIpoptBound(p.u(i));
    }
    return true;
  }

  bool get_variables_linearity(Index n, LinearityType* var_types) override {
    // A variable is linear if its row and column of H are zero.
    for (Index i = 0; i < n; ++i) {
      var_types[i] = problem_->H.row(i).isZero(0.0) ? LINEAR : NON_LINEAR;
    }
    return true;
  }

  bool get_constraints_linearity(Index m, LinearityType* types) override {
    std::fill(types, types + m, LINEAR);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z,
                          Number* z_L, Number* z_U, Index m, bool init_lambda,
                          Number* lambda) override {
    if (init_x) {
      if (start_from_last_x_ && x_.size() == n) {
        std::copy(x_.data(), x_.data() + n, x);
      } else {
        // 0 clamped into the bounds; Ipopt pushes it into the interior.
        for (Index i = 0; i < n; ++i) {
          x[i] = std::clamp(0.0, problem_->lb(i), std::max(problem_->lb(i),
                                                           problem_->ub(i)));
        }
      }
    }
    if (init_z) {
      if (z_L_.size() != n) return false;
      std::copy(z_L_.data(), z_L_.data() + n, z_L);
      std::copy(z_U_.data(), z_U_.data() + n, z_U);
    }
    if (init_lambda) {
      if (lambda_.size() != m) return false;
      std::copy(lambda_.data(), lambda_.data() + m, lambda);
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    f = 0.5 * xv.dot(problem_->H * xv) + problem_->g.dot(xv);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x,
                   Number* grad) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::Map<Eigen::VectorXd>(grad, n).noalias() = problem_->H * xv;
    Eigen::Map<Eigen::VectorXd>(grad, n) += problem_->g;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index m,
              Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    const Index m_eq = problem_->num_equalities();
    Eigen::Map<Eigen::VectorXd>(g, m_eq).noalias() = problem_->A_eq * xv;
    Eigen::Map<Eigen::VectorXd>(g + m_eq, m - m_eq).noalias() =
        problem_->C * xv;
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele,
                  Index* i_row, Index* j_col, Number* values) override {
    if (values == nullptr) {
      Index k = 0;
      for (Index r = 0; r < m; ++r) {
        for (Index c = 0; c < n; ++c, ++k) {
          i_row[k] = r;
          j_col[k] = c;
        }
      }
      return true;
    }
    using RowMajor =
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Index m_eq = problem_->num_equalities();
    Eigen::Map<RowMajor>(values, m_eq, n) = problem_->A_eq;
    Eigen::Map<RowMajor>(values + m_eq * n, m - m_eq, n) = problem_->C;
    return true;
  }

  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor,
              Index m, const Number* lambda, bool new_lambda, Index nele,
              Index* i_row, Index* j_col, Number* values) override {
    // The constraints are linear: the Lagrangian's Hessian is obj_factor * H.
    Index k = 0;
    for (Index r = 0; r < n; ++r) {
      for (Index c = 0; c <= r; ++c, ++k) {
        if (values == nullptr) {
          i_row[k] = r;
          j_col[k] = c;
        } else {
          values[k] = obj_factor * problem_->H(r, c);
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x,
                         const Number* z_L, const Number* z_U, Index m,
                         const Number* g, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    z_L_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    z_U_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    finalized_ = true;
  }

  // Forgets the last result (before a solve) so a failed solve is visible.
  void ClearFinalized() { finalized_ = false; }
  bool finalized() const { return finalized_; }
  // Forgets the warm start (after a failed solve).
  void ForgetPoint() {
    x_.resize(0);
    z_L_.resize(0);
    z_U_.resize(0);
    lambda_.resize(0);
  }
  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& z_L() const { return z_L_; }
  const Eigen::VectorXd& z_U() const { return z_U_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }

 private:
  const QpProblem* problem_ = nullptr;
  bool start_from_last_x_ = false;
  bool finalized_ = false;
  Eigen::VectorXd x_, z_L_, z_U_, lambda_;  // the last returned point
};

void CheckSizes(const QpProblem& p) {
  p.CheckSizes("IpoptSolver::Solve");
  if (p.num_variables() == 0) {
    throw std::invalid_argument("IpoptSolver::Solve: problem has no variables");
  }
}

bool AllFinite(const Eigen::VectorXd& v) { return v.allFinite(); }

}  // namespace

struct IpoptSolver::Impl {
  SolverOptions options;
  IpoptConfig config;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<QpTnlp> tnlp;
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp_base;  // the same object, as Ipopt takes it
  bool optimized_once = false;  // OptimizeTNLP has run (ReOptimize allowed)
  int last_n = -1, last_m_eq = -1, last_m_in = -1;
  // Values of the options switched per solve (Ipopt's defaults until set).
  const char* warm_start_init_point = "no";
  const char* alpha_for_y = "primal";
  const char* linear_solver = "mumps";
  const char* dependency_detector = "none";
  bool last_reoptimized = false;
  QpSolution solution;
  QpMultipliers multipliers;

  // Sets option `name` to `value` unless `current` already says so.
  void SwitchOption(const char* name, const char*& current, const char* value) {
    if (std::strcmp(current, value) == 0) return;
    if (!app->Options()->SetStringValue(name, value)) {
      throw std::logic_error(std::string("IpoptSolver: Ipopt refused option ") + name + " " +
                             value);
    }
    current = value;
  }
};

IpoptSolver::IpoptSolver(const SolverOptions& options,
                         const IpoptConfig& config)
    : impl_(std::make_unique<Impl>()) {
  if (options.max_iterations <= 0) {
    throw std::invalid_argument(
        "solver_options.max_iterations: expected an integer > 0, got " +
        std::to_string(options.max_iterations));
  }
  if (!(options.tolerance > 0.0)) {
    throw std::invalid_argument(
        "solver_options.tolerance: expected a number > 0, got " +
        std::to_string(options.tolerance));
  }
  Impl& s = *impl_;
  s.options = options;
  s.config = config;
  // No console journal: nothing Ipopt reports can reach stdout.
  s.app = new Ipopt::IpoptApplication(/*create_console_out=*/false);
  s.tnlp = new QpTnlp();
  s.tnlp_base = Ipopt::GetRawPtr(s.tnlp);
  Ipopt::OptionsList& o = *s.app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");
  o.SetStringValue("hessian_constant", "yes");
  o.SetStringValue("jac_c_constant", "yes");
  o.SetStringValue("jac_d_constant", "yes");
  o.SetStringValue("mu_strategy", "adaptive");
  if (config.mehrotra) o.SetStringValue("mehrotra_algorithm", "yes");
  o.SetNumericValue("tol", options.tolerance);
  // Ipopt relaxes every bound by bound_relax_factor * max(1, |bound|)
  // (default 1e-8), which the returned point may use up.
  o.SetNumericValue("bound_relax_factor", 0.0);
  o.SetNumericValue("constr_viol_tol", std::max(options.tolerance, 1e-12));
  o.SetIntegerValue("max_iter", options.max_iterations);
  o.SetStringValue("warm_start_init_point", "no");
  // When warm starting, keep the previous point where it is instead of
  // pushing it 1e-3 into the interior.
  o.SetNumericValue("warm_start_bound_push", 1e-9);
  o.SetNumericValue("warm_start_slack_bound_push", 1e-9);
  o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
  // The options below cut linear-solver calls: on these ~100 x 100 KKT
  // systems every call has a large fixed cost (with MUMPS most of a solve;
  // controllers/solvers/README.md).
  // min_refinement_steps stays at Ipopt's default (1): with 0 (no forced
  // refinement back-solve) and MUMPS, which systems above the dense
  // solver's size still get, Ipopt fails with a numerical error on one of
  // the random cross-check QPs of active_set_solver_test ("active-set agrees
  // with ipopt on 1000 random stack-sized QPs": a near-singular H with
  // variables it couples to none, and equality rows).
  // The probing mu oracle (Mehrotra's affine-scaling probe, one back-solve)
  // rather than the quality function's golden-section search: a few more
  // iterations, fewer back-solves in all. Unlike mehrotra_algorithm it keeps
  // the line search, so the restoration phase still proves infeasibility.
  o.SetStringValue("mu_oracle", "probing");
  // MUMPS ordering AMD rather than automatic: a cheaper analysis and
  // factorisation on these small dense-block KKT systems, where MUMPS runs.
  o.SetIntegerValue("mumps_pivot_order", 0);
  // For the dense solver in MA27's slot (ipopt_ma27_slot.h, switched on per
  // solve): no scaling by Ipopt (the slot equilibrates; Ipopt's default with
  // MA27 is HSL's MC19, which is not there; with MUMPS it is none anyway),
  // and the workspace it asks for, not Ipopt's default of five times that.
  ma27_slot::RegisterWithIpopt();
  o.SetStringValue("linear_system_scaling", "none");
  o.SetNumericValue("ma27_la_init_factor", 1.0);
  o.SetNumericValue("ma27_liw_init_factor", 1.0);
  // The slot ignores the pivot tolerance, so Ipopt's way to ask for a more
  // accurate factorisation (raise ma27_pivtol up to ma27_pivtolmax and
  // refactorise) would only repeat the same factorisation: no room for it.
  o.SetNumericValue("ma27_pivtolmax", 1e-8);
  // "" skips reading an ipopt.opt file from the working directory.
  if (s.app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("IpoptSolver: Ipopt failed to initialise");
  }
}

IpoptSolver::~IpoptSolver() = default;

const QpMultipliers& IpoptSolver::multipliers() const {
  return impl_->multipliers;
}

bool IpoptSolver::last_solve_reoptimized() const {
  return impl_->last_reoptimized;
}

const QpSolution& IpoptSolver::Solve(const QpProblem& problem) {
  CheckSizes(problem);
  Impl& s = *impl_;
  const int n = problem.num_variables();
  const int m_eq = problem.num_equalities();
  const int m_in = problem.num_inequalities();
  const bool same_sizes =
      n == s.last_n && m_eq == s.last_m_eq && m_in == s.last_m_in;

  QpTnlp& tnlp = *s.tnlp;
  tnlp.set_problem(&problem);
  const bool have_x = tnlp.x().size() == n;
  const bool have_point = have_x && tnlp.lambda().size() == m_eq + m_in;
  tnlp.set_start(s.options.warm_start && have_x);
  s.SwitchOption("warm_start_init_point", s.warm_start_init_point,
                 s.options.warm_start && same_sizes && have_point ? "yes" : "no");
  // Without equality rows, y holds only the inequality rows' multipliers
  // (the bound multipliers of their slacks in disguise), so they take the
  // bound multipliers' step rather than the primal one, which saves
  // iterations on the squat's levels (all without equality rows).
  // With equality rows it is Ipopt's default: with bound-mult and MUMPS,
  // Ipopt failed (numerical error) on one of active_set_solver_test's random
  // cross-check QPs.
  s.SwitchOption("alpha_for_y", s.alpha_for_y, m_eq == 0 ? "bound-mult" : "primal");
  // Removes linearly dependent equality rows (A_eq, and C rows with l == u,
  // which Ipopt treats as equalities) before the solve. Without it, with
  // MUMPS, a repeated row makes Ipopt crawl to an "acceptable" point far
  // from the optimum ("ipopt: a repeated (rank-deficient) equality row still
  // solves"). Only when there are such rows: Ipopt makes the detector's MUMPS
  // instance in every solve that asks for it, rows or not.
  bool has_equalities = m_eq > 0;
  for (int i = 0; i < m_in && !has_equalities; ++i) {
    has_equalities = problem.l(i) == problem.u(i);
  }
  s.SwitchOption("dependency_detector", s.dependency_detector,
                 s.config.detect_dependent_equalities && has_equalities ? "mumps" : "none");
  // The KKT system has a row per variable, slack and constraint row (fewer
  // when variables are fixed).
  const bool dense = s.config.linear_solver == IpoptConfig::LinearSolver::kDense &&
                     n + m_eq + 2 * m_in <= ma27_slot::kMaxDimension;
  s.SwitchOption("linear_solver", s.linear_solver, dense ? "ma27" : "mumps");
  tnlp.ClearFinalized();

  Ipopt::ApplicationReturnStatus ret;
  s.last_reoptimized = s.config.reoptimize && s.optimized_once && same_sizes;
  if (s.last_reoptimized) {
    ret = s.app->ReOptimizeTNLP(s.tnlp_base);
  } else {
    ret = s.app->OptimizeTNLP(s.tnlp_base);
  }
  tnlp.set_problem(nullptr);
  s.optimized_once = true;
  s.last_n = n;
  s.last_m_eq = m_eq;
  s.last_m_in = m_in;

  QpSolution& sol = s.solution;
  sol.infeasible_rows.clear();
  switch (ret) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found:
      sol.status = SolverStatus::kSolved;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      sol.status = SolverStatus::kInfeasible;
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
      sol.status = SolverStatus::kMaxIterations;
      break;
    default:
      sol.status = SolverStatus::kNumericalError;
      break;
  }
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = s.app->Statistics();
  sol.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;

  QpMultipliers& mult = s.multipliers;
  const bool usable = sol.status != SolverStatus::kNumericalError &&
                      tnlp.finalized() && AllFinite(tnlp.x()) &&
                      AllFinite(tnlp.z_L()) && AllFinite(tnlp.z_U()) &&
                      AllFinite(tnlp.lambda());
  if (!usable) {
    // A failed solve returns a defined, finite x = 0 and no warm start.
    sol.status = SolverStatus::kNumericalError;
    sol.x.setZero(n);
    sol.objective = 0.0;
    mult.lambda_eq.setZero(m_eq);
    mult.lambda_in.setZero(m_in);
    mult.z_lower.setZero(n);
    mult.z_upper.setZero(n);
    tnlp.ForgetPoint();
    return sol;
  }
  sol.x = tnlp.x();
  sol.objective = 0.5 * sol.x.dot(problem.H * sol.x) + problem.g.dot(sol.x);
  mult.lambda_eq = tnlp.lambda().head(m_eq);
  mult.lambda_in = tnlp.lambda().tail(m_in);
  mult.z_lower = tnlp.z_L();
  mult.z_upper = tnlp.z_U();
  // Ipopt removes fixed variables (lb == ub) and reports z = 0 for them;
  // recover their bound multiplier from stationarity instead.
  bool any_fixed = false;
  for (int i = 0; i < n; ++i) any_fixed |= problem.lb(i) == problem.ub(i);
  if (any_fixed) {
    Eigen::VectorXd r = problem.H * sol.x + problem.g;
    if (m_eq > 0) r.noalias() += problem.A_eq.transpose() * mult.lambda_eq;
    if (m_in > 0) r.noalias() += problem.C.transpose() * mult.lambda_in;
    for (int i = 0; i < n; ++i) {
      if (problem.lb(i) != problem.ub(i)) continue;
      mult.z_lower(i) = std::max(r(i), 0.0);
      mult.z_upper(i) = std::max(-r(i), 0.0);
    }
  }
  if (sol.status == SolverStatus::kInfeasible) {
    // The point is the restoration phase's, not a solution: do not start the
    // next tick from it.
    tnlp.ForgetPoint();
  }

  if (sol.status == SolverStatus::kInfeasible && m_in > 0) {
    const Eigen::VectorXd cx = problem.C * sol.x;
    for (int i = 0; i < m_in; ++i) {
      const double below = problem.l(i) - cx(i);
      const double above = cx(i) - problem.u(i);
      const bool violated =
          (below > 1e-6 * std::max(1.0, std::abs(problem.l(i)))) ||
          (above > 1e-6 * std::max(1.0, std::abs(problem.u(i))));
      if (violated) sol.infeasible_rows.push_back(i);
    }
    if (sol.infeasible_rows.empty()) {
      const double largest = mult.lambda_in.cwiseAbs().maxCoeff();
      if (largest > 0.0) {
        for (int i = 0; i < m_in; ++i) {
          if (std::abs(mult.lambda_in(i)) >= 0.5 * largest) {
            sol.infeasible_rows.push_back(i);
          }
        }
      }
    }
  }
  return sol;
}

}  // namespace wbc::controllers
