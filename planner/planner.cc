#include "planner/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "controllers/solvers/ipopt_ma27_slot.h"

namespace wbc::planner {
namespace {

constexpr double kInfinity = 1e20;
// The barrier parameter a warm solve starts with, and how far inside their
// bounds it moves the variables and multipliers, and the rows' slacks.
constexpr double kWarmBarrier = 1e-6;
constexpr double kWarmPush = 1e-6;
constexpr double kWarmSlackPush = 1e-9;
// The Hessian's forward-difference step, relative to a variable's size.
constexpr double kHessianStep = 1e-6;
// Rounds of adding pairs the answer brought through the margin.
constexpr int kMaxPairRounds = 3;
using Index = Ipopt::Index;
using Number = Ipopt::Number;

// A task of a level above kept where that level left it: its rows within
// [lo, hi].
struct KeptTask {
  const PlanTask* task;
  Eigen::VectorXd lo, hi;
};

// One level as Ipopt's TNLP: the level's objective, the hard rows, then the
// rows of the tasks above (KeptTask).
class LevelNlp final : public Ipopt::TNLP {
 public:
  LevelNlp(PlanProblem* p, int level, const std::vector<KeptTask>& kept, Eigen::VectorXd x0,
           const Eigen::VectorXd* multipliers)
      : p_(p), level_(level), kept_(kept), x0_(std::move(x0)) {
    for (const KeptTask& k : kept_) kept_rows_ += static_cast<int>(k.lo.size());
    if (multipliers != nullptr && multipliers->size() == num_rows() + 2 * p->num_variables())
      multipliers0_ = *multipliers;
    grad_.resize(p->num_variables());
  }

  int num_rows() const { return p_->num_hard_rows() + kept_rows_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = p_->num_variables();
    m = num_rows();
    nnz_jac_g = n * m;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    Eigen::VectorXd lo, hi;
    p_->VariableBounds(&lo, &hi);
    Eigen::Map<Eigen::VectorXd>(x_l, n) = lo;
    Eigen::Map<Eigen::VectorXd>(x_u, n) = hi;
    const int h = p_->num_hard_rows();
    Eigen::Map<Eigen::VectorXd>(g_l, h) = p_->hard_lo();
    Eigen::Map<Eigen::VectorXd>(g_u, h) = p_->hard_hi();
    int r = h;
    for (const KeptTask& k : kept_) {
      for (int i = 0; i < k.lo.size(); ++i, ++r) {
        g_l[r] = k.lo(i);
        g_u[r] = k.hi(i);
      }
    }
    return r == m;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = x0_;
    // The warm start's multipliers: [lambda (m); z_L (n); z_U (n)].
    const bool warm = multipliers0_.size() == m + 2 * n;
    if (init_z) {
      if (warm) {
        Eigen::Map<Eigen::VectorXd>(z_L, n) = multipliers0_.segment(m, n);
        Eigen::Map<Eigen::VectorXd>(z_U, n) = multipliers0_.segment(m + n, n);
      } else {
        std::fill(z_L, z_L + n, 0.0);
        std::fill(z_U, z_U + n, 0.0);
      }
    }
    if (init_lambda) {
      if (warm) Eigen::Map<Eigen::VectorXd>(lambda, m) = multipliers0_.head(m);
      else std::fill(lambda, lambda + m, 0.0);
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override {
    Update(n, x, new_x);
    f = f_;
    return std::isfinite(f_);
  }
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* g) override {
    Update(n, x, new_x);
    Eigen::Map<Eigen::VectorXd>(g, n) = grad_;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    Update(n, x, new_x);
    const int h = p_->num_hard_rows();
    Eigen::Map<Eigen::VectorXd>(g, h) = p_->hard();
    Eigen::Map<Eigen::VectorXd>(g + h, m - h) = kept_value_;
    return p_->hard().allFinite() && kept_value_.allFinite();
  }
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (Index r = 0, k = 0; r < m; ++r)
        for (Index c = 0; c < n; ++c, ++k) {
          iRow[k] = r;
          jCol[k] = c;
        }
      return true;
    }
    Update(n, x, new_x);
    const int h = p_->num_hard_rows();
    Eigen::Map<Eigen::Matrix<Number, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(values, m, n);
    J.topRows(h) = p_->hard_jacobian();
    J.bottomRows(m - h) = kept_jacobian_;
    return true;
  }

  // The Hessian of the Lagrangian obj_factor f + lambda^T g by forward
  // differences of its gradient, which is exact (analytic Jacobians), along
  // the nv configuration directions only: every row is linear in the
  // wrenches (plan_problem.h), so their block is zero and their cross terms
  // are the configuration columns' wrench rows; symmetrised, lower triangle.
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda, bool,
              Index, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      for (Index r = 0, k = 0; r < n; ++r)
        for (Index c = 0; c <= r; ++c, ++k) {
          iRow[k] = r;
          jCol[k] = c;
        }
      return true;
    }
    const Eigen::Map<const Eigen::VectorXd> x0(x, n), l(lambda, m);
    Update(n, x, new_x);
    const Eigen::VectorXd g0 = LagrangianGradient(obj_factor, l);
    const int nv = p_->robot().nv();
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd xi = x0;
    for (Index i = 0; i < nv; ++i) {
      const double h = kHessianStep * std::max(1.0, std::abs(x0(i)));
      xi(i) = x0(i) + h;
      Update(n, xi.data(), true);
      H.col(i) = (LagrangianGradient(obj_factor, l) - g0) / h;
      xi(i) = x0(i);
    }
    H.topRightCorner(nv, n - nv) = H.bottomLeftCorner(n - nv, nv).transpose();
    Update(n, x, true);  // the model back at x for the calls that follow
    for (Index r = 0, k = 0; r < n; ++r)
      for (Index c = 0; c <= r; ++c, ++k) values[k] = 0.5 * (H(r, c) + H(c, r));
    return H.allFinite();
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    multipliers_.resize(m + 2 * n);
    multipliers_ << lambda_, Eigen::Map<const Eigen::VectorXd>(z_L, n), Eigen::Map<const Eigen::VectorXd>(z_U, n);
  }

  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }
  // lambda, z_L, z_U: what a warm start of the same rows takes.
  const Eigen::VectorXd& multipliers() const { return multipliers_; }

 private:
  void Update(Index n, const Number* x, bool new_x) {
    if (!new_x && evaluated_) return;
    p_->Evaluate(Eigen::Map<const Eigen::VectorXd>(x, n));
    f_ = p_->Objective(level_, &grad_);
    kept_value_.resize(kept_rows_);
    kept_jacobian_.resize(kept_rows_, n);
    int r = 0;
    Eigen::VectorXd v;
    Eigen::MatrixXd J;
    for (const KeptTask& k : kept_) {
      p_->TaskRows(*k.task, &v, &J);
      kept_value_.segment(r, v.size()) = v;
      kept_jacobian_.middleRows(r, v.size()) = J;
      r += static_cast<int>(v.size());
    }
    evaluated_ = true;
  }

  // obj_factor grad f + J^T lambda at the last Update.
  Eigen::VectorXd LagrangianGradient(double obj_factor, const Eigen::VectorXd& lambda) const {
    const int h = p_->num_hard_rows();
    return obj_factor * grad_ + p_->hard_jacobian().transpose() * lambda.head(h) +
           kept_jacobian_.transpose() * lambda.tail(kept_rows_);
  }

  PlanProblem* p_;
  int level_;
  const std::vector<KeptTask>& kept_;
  int kept_rows_ = 0;
  Eigen::VectorXd x0_, multipliers0_, x_, lambda_, multipliers_;
  bool evaluated_ = false;
  double f_ = 0.0;
  Eigen::VectorXd grad_, kept_value_;
  Eigen::MatrixXd kept_jacobian_;
};

std::string StatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Ipopt_Error_" + std::to_string(static_cast<int>(s));
  }
}

// One level's solve, as Ipopt answered it.
struct LevelSolve {
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  int iterations = 0;
  bool solved = false;
  Eigen::VectorXd lambda, multipliers;  // when solved: LevelNlp's
  Eigen::VectorXd q, w;                 // when solved: the answer's configuration and wrenches
  std::vector<int> pairs;                  // its distance rows' pairs
};

// Where a level's solve starts: a configuration, wrenches, and (warm) the
// multipliers of a previous solve of the same rows.
struct LevelStart {
  const Eigen::VectorXd& q;
  const Eigen::VectorXd& w;
  const Eigen::VectorXd* multipliers;
};

// Ipopt's options for a level of n variables and m rows.
void SetOptions(const PlannerOptions& options, int n, int m, bool warm, bool derivative_test,
                Ipopt::OptionsList* o) {
  o->SetIntegerValue("print_level", 0);
  o->SetStringValue("sb", "yes");
  if (options.hessian == "limited-memory") {
    o->SetStringValue("hessian_approximation", "limited-memory");
    o->SetIntegerValue("limited_memory_max_history", n);
  }
  o->SetStringValue("mu_strategy", "adaptive");
  o->SetNumericValue("tol", options.tolerance);
  o->SetNumericValue("constr_viol_tol", 1e-8);
  o->SetIntegerValue("max_iter", options.max_iterations);
  // The dense LDL^T in MA27's slot for the small KKT systems.
  o->SetStringValue("linear_solver", n + 2 * m <= controllers::ma27_slot::kMaxDimension ? "ma27" : "mumps");
  if (warm) {
    // From the previous answer and its multipliers, with the barrier where
    // that solve ended rather than at its default 0.1, and the slacks of
    // the rows at their bounds left there (Ipopt's default pushes them 1e-3
    // inside, off the optimum: a warm start at an answer then took 7 to 13
    // iterations per level instead of 1).
    o->SetStringValue("warm_start_init_point", "yes");
    o->SetNumericValue("mu_init", kWarmBarrier);
    o->SetNumericValue("warm_start_bound_push", kWarmPush);
    o->SetNumericValue("warm_start_mult_bound_push", kWarmPush);
    o->SetNumericValue("warm_start_bound_frac", kWarmSlackPush);
    o->SetNumericValue("warm_start_slack_bound_push", kWarmSlackPush);
    o->SetNumericValue("warm_start_slack_bound_frac", kWarmSlackPush);
  }
  if (derivative_test) {
    o->SetStringValue("derivative_test", options.derivative_test);
    o->SetNumericValue("derivative_test_perturbation", 1e-7);
    o->SetNumericValue("derivative_test_tol", 1e-4);
    o->SetStringValue("output_file", options.derivative_test_file);
    o->SetIntegerValue("file_print_level", 4);
  }
}

// Level k from `start`, with the rows of the levels above (kept) and the
// distance rows SelectPairs chose last; warm from start.multipliers when
// they fit its rows.
LevelSolve SolveOnce(PlanProblem& p, int k, const std::vector<KeptTask>& kept, const LevelStart& start,
                     const PlannerOptions& options) {
  p.SetChart(start.q);
  Ipopt::SmartPtr<LevelNlp> nlp = new LevelNlp(&p, k, kept, p.Variables(start.q, start.w), start.multipliers);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  const int n = p.num_variables(), m = nlp->num_rows();
  const bool warm = start.multipliers != nullptr && start.multipliers->size() == m + 2 * n;
  SetOptions(options, n, m, warm, k == 0 && options.derivative_test != "none", app->Options().operator->());
  if (app->Initialize("") != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt: cannot initialise");
  LevelSolve solve;
  solve.status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  solve.iterations = IsValid(stats) ? stats->IterationCount() : 0;
  solve.solved = (solve.status == Ipopt::Solve_Succeeded || solve.status == Ipopt::Solved_To_Acceptable_Level) &&
                 nlp->x().size() == n;
  if (solve.solved) {
    solve.lambda = nlp->lambda();
    solve.multipliers = nlp->multipliers();
    solve.q = p.Configuration(nlp->x());
    solve.w = nlp->x().tail(n - p.robot().nv());
  }
  return solve;
}

// Level k from `start` with the distance rows of `pairs`; a pair the answer
// brought through the margin joins the rows and the level is solved again
// (each round with one more pair at least). Iterations over the rounds.
LevelSolve SolveLevel(PlanProblem& p, int k, const std::vector<KeptTask>& kept, const LevelStart& start,
                      std::vector<int> pairs, const PlannerOptions& options) {
  LevelSolve solve = SolveOnce(p, k, kept, start, options);
  int iterations = solve.iterations;
  for (int round = 0; solve.solved && round < kMaxPairRounds; ++round) {
    std::vector<int> missing;
    for (int pair : p.PenetratingPairs(solve.q, kRowTolerance))
      if (std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) missing.push_back(pair);
    if (missing.empty()) break;
    missing.insert(missing.end(), pairs.begin(), pairs.end());
    pairs = p.SelectPairs(start.q, 0.0, missing);
    solve = SolveOnce(p, k, kept, start, options);
    iterations += solve.iterations;
  }
  solve.iterations = iterations;
  solve.pairs = std::move(pairs);
  return solve;
}

// Level k's tasks kept for the levels below (appended to *kept): each row
// within kRowTolerance of where its level left it, a Lowest task's height
// only from above. Returns the leakage bound those rows allow (tol_k).
double KeepLevel(const PlanProblem& p, int k, std::vector<KeptTask>* kept) {
  double tolerance = 0.0;
  for (const PlanTask& task : p.plan().levels[k]) {
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    p.TaskRows(task, &r, &J);
    KeptTask keep{&task, r.array() - kRowTolerance, r.array() + kRowTolerance};
    if (task.type == PlanTask::Type::kLowest) {
      keep.lo.setConstant(-kInfinity);
      tolerance += task.weight * kRowTolerance;
    } else {
      tolerance += task.weight * (r.cwiseAbs().sum() * kRowTolerance + 0.5 * r.size() * kRowTolerance * kRowTolerance);
    }
    kept->push_back(std::move(keep));
  }
  return tolerance;
}

// The largest |row| of level k's Position and Orientation tasks at the last
// Evaluate (a Lowest task has no target, a Posture is a preference).
double MaxResidual(const PlanProblem& p, int k) {
  double largest = 0.0;
  for (const PlanTask& task : p.plan().levels[k]) {
    if (task.type == PlanTask::Type::kLowest || task.type == PlanTask::Type::kPosture) continue;
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    p.TaskRows(task, &r, &J);
    if (r.size() > 0) largest = std::max(largest, r.cwiseAbs().maxCoeff());
  }
  return largest;
}

double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct Planner::Warm {
  // A level's answer, its multipliers and its distance rows' pairs.
  struct Level {
    Eigen::VectorXd q, w, multipliers;
    std::vector<int> pairs;
  };
  Eigen::VectorXd q, w;  // the plan's answer (SetStart: where the next solve starts)
  std::vector<Level> levels;
};

Planner::Planner(PlanProblem* problem, PlannerOptions options)
    : problem_(problem), options_(std::move(options)) {}

Planner::~Planner() = default;

void Planner::SetStart(const Eigen::VectorXd& q, const Eigen::VectorXd& w) {
  warm_ = std::make_unique<Warm>();
  warm_->q = q;
  warm_->w = w;
}

PlanResult Planner::Solve(bool warm) {
  const auto start = std::chrono::steady_clock::now();
  PlanProblem& p = *problem_;
  const bool use_warm = warm && warm_ != nullptr;
  Eigen::VectorXd q = use_warm ? warm_->q : p.start();
  Eigen::VectorXd w = use_warm ? warm_->w : p.BalancedWrenches(q);

  controllers::ma27_slot::RegisterWithIpopt();
  PlanResult result;
  result.solved = true;
  std::vector<KeptTask> kept;
  auto next = std::make_unique<Warm>();  // this call's answer, for the next
  for (int k = 0; k < static_cast<int>(p.plan().levels.size()); ++k) {
    const auto level_start = std::chrono::steady_clock::now();
    // Warm: from this level's previous answer with its multipliers and
    // pairs (a primal-dual point of the same rows: at an unchanged plan's
    // answer Ipopt stops at once). Cold, or when that fails (a limit lowered
    // below the previous answer's torques, say): from the level above's
    // answer, without multipliers.
    LevelSolve solve;
    int iterations = 0;
    if (use_warm && k < static_cast<int>(warm_->levels.size())) {
      const Warm::Level& previous = warm_->levels[k];
      solve = SolveLevel(p, k, kept, {previous.q, previous.w, &previous.multipliers},
                         p.SelectPairs(previous.q, 0.0, previous.pairs), options_);
      iterations = solve.iterations;
    }
    if (!solve.solved) {
      solve = SolveLevel(p, k, kept, {q, w, nullptr}, p.SelectPairs(q, kPairSelectionDistance, {}), options_);
      iterations += solve.iterations;
    }
    LevelResult level;
    level.iterations = iterations;
    level.status = StatusName(solve.status);
    level.solved = solve.solved;
    if (level.solved) {
      q = solve.q;
      w = solve.w;
      p.SetChart(q);
      p.Evaluate(p.Variables(q, w));
      level.row_multipliers = solve.lambda.head(p.num_hard_rows());
      level.objective = p.Objective(k);
      level.tolerance = KeepLevel(p, k, &kept);
      next->levels.push_back({q, w, solve.multipliers, solve.pairs});
    } else {
      level.row_multipliers = Eigen::VectorXd::Zero(p.num_hard_rows());
      level.objective = p.Objective(k);  // at Ipopt's last iterate
    }
    level.time_ms = MillisecondsSince(level_start);
    result.solved = result.solved && level.solved;
    result.levels.push_back(level);
    if (!level.solved) break;
  }
  // The answer: the last solved level's, evaluated once more for the
  // report, with every pair near it or through the margin among the rows.
  p.SelectPairs(q, kPairSelectionDistance, p.PenetratingPairs(q, 0.0));
  p.SetChart(q);
  const Eigen::VectorXd x = p.Variables(q, w);
  p.Evaluate(x);
  result.met = result.solved;
  for (size_t k = 0; k < result.levels.size(); ++k) {
    LevelResult& level = result.levels[k];
    level.final_objective = p.Objective(static_cast<int>(k));
    level.leakage = level.final_objective - level.objective;
    level.max_residual = MaxResidual(p, static_cast<int>(k));
    level.met = level.max_residual <= kMetResidual;
    result.met = result.met && level.met;
  }
  result.q = q;
  result.w = w;
  result.tau = p.tau();
  Eigen::VectorXd lo, hi;
  p.VariableBounds(&lo, &hi);
  const Eigen::VectorXd& h = p.hard();
  result.max_hard_violation = std::max({(p.hard_lo() - h).maxCoeff(), (h - p.hard_hi()).maxCoeff(),
                                        (lo - x).maxCoeff(), (x - hi).maxCoeff(), 0.0});
  if (result.solved) {
    next->q = q;
    next->w = w;
    warm_ = std::move(next);
  }
  result.time_ms = MillisecondsSince(start);
  return result;
}

}  // namespace wbc::planner
