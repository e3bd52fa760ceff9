#include "controllers/stack/stack.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "controllers/stack/level_problem.h"
#include "controllers/stack/null_space_chain.h"
#include "controllers/stack/task_rows.h"

namespace wbc::controllers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Clock = std::chrono::steady_clock;

double MicrosecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

// Which constraints a solve stacks.
enum class ConstraintMode {
  kAll,              // every active constraint, as given
  kHardOnly,         // the ones not relaxed at this stage (the relaxation level)
  kHardPlusRelaxed,  // the ones not relaxed, then the relaxed rows R
};

// How a pass over the levels ended.
enum class RunEnd { kAllSolved, kMaxIter, kInfeasible, kError };

// The stack's status after a pass over the levels; `solved` is what a pass
// in which every level solved means (kSolved, or kRelaxed after relaxation).
StackStatus ToStackStatus(RunEnd end, StackStatus solved) {
  switch (end) {
    case RunEnd::kAllSolved: return solved;
    case RunEnd::kMaxIter: return StackStatus::kMaxIter;
    case RunEnd::kError: return StackStatus::kError;
    case RunEnd::kInfeasible: return StackStatus::kInfeasible;
  }
  return StackStatus::kError;
}

// Appends the rows i with l(i) > u(i) and m_in + i for lb(i) > ub(i).
// Returns true if any.
bool FindInconsistentBounds(const Eigen::VectorXd& l, const Eigen::VectorXd& u,
                            const Eigen::VectorXd& lb, const Eigen::VectorXd& ub,
                            std::vector<int>& rows) {
  const Eigen::Index m_in = l.size();
  for (Eigen::Index i = 0; i < m_in; ++i) {
    if (l(i) > u(i)) rows.push_back(static_cast<int>(i));
  }
  for (Eigen::Index i = 0; i < lb.size(); ++i) {
    if (lb(i) > ub(i)) rows.push_back(static_cast<int>(m_in + i));
  }
  return !rows.empty();
}

bool HasFiniteEntry(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isfinite(v(i))) return true;
  }
  return false;
}

void ResetLevelResult(LevelResult& r) {
  r.status = SolverStatus::kNumericalError;
  r.iterations = 0;
  r.time_us = 0.0;
  r.infeasible_rows.clear();
  r.skipped = true;
  r.equality_rank = 0;
}

}  // namespace

const char* ToString(StackStatus status) {
  switch (status) {
    case StackStatus::kSolved:
      return "solved";
    case StackStatus::kRelaxed:
      return "relaxed";
    case StackStatus::kInfeasible:
      return "infeasible";
    case StackStatus::kMaxIter:
      return "max_iter";
    case StackStatus::kError:
      return "error";
  }
  return "unknown";
}

// A level: its tasks' rows, its QP, its back-end and its answer.
struct StackLevel {
  std::vector<TaskRows> rows;          // per task
  std::vector<std::vector<int>> dofs;  // per task: columns of its disabled joints
  std::vector<char> mapped;            // per task: dofs filled by Solve(robot)
  LevelProblem problem;
  UnconstrainedMinimum unconstrained;
  ShortcutSchedule shortcut;
  std::unique_ptr<QpSolver> solver;
  Eigen::VectorXd x;  // (nv) x_k*
};

// The relaxation at a stage: the rows of the constraints relaxed at it
// (their C rows, and one identity row per variable when they have a finite
// bound) R, rl, ru become the soft task of a relaxation level solved first,
// over (x, s):
//   min 1/2 ||s||^2 + eps/2 ||x||^2
//   s.t. rl <= R x - s <= ru,  |s_i| <= the row's relaxation_limit,
//        the constraints not relaxed at the stage.
// Its optimality is kept (up to a margin) simply: the levels below see the
// rows R with bounds widened just enough to hold y = R x_relax*,
// rl' = min(rl, y), ru' = max(ru, y) (plus 10 * solver tolerance *
// max(1, |y|) on widened rows only), so no lower level can increase any
// violation.
struct Relaxation {
  int stage = 0;  // the stage being tried (0: none)
  Eigen::MatrixXd R;              // (m_r x nv)
  Eigen::VectorXd rl, ru, rmax;   // (m_r) bounds (widened after a solve), the most each may move
  Eigen::VectorXd y;              // (m_r) R x_relax
  std::unique_ptr<QpSolver> solver;
  QpProblem problem;
  Eigen::VectorXd x;  // (nv) x_relax*
};

struct Stack::Impl {
  Impl(StackOptions options, int nv)
      : options(std::move(options)), nv(nv), chain(nv) {}

  void StackConstraints(ConstraintMode mode);
  void BuildRelaxableRows();
  void MapInfeasibleRows(const QpSolution& sol, int k, std::vector<int>& rows) const;
  // Level k's answer from its unconstrained minimum or its back-end.
  RunEnd SolveLevel(int k, LevelResult& lr);
  RunEnd RunLevels();
  // Solves the relaxation level of relaxation.stage; on success widens rl,
  // ru. Returns the end.
  RunEnd SolveRelaxation();
  // Tries the stages in order until one's relaxation is feasible, then the
  // levels again with its rows relaxed.
  StackStatus Relax();
  // Whether c's rows are soft at the current relaxation stage.
  bool Soft(const Constraint& c) const {
    return c.active() && c.relaxable() && c.relaxation_stage() == relaxation.stage;
  }
  void CheckConstraint(const Constraint& c) const;
  void BuildAllTaskRows(const Eigen::Ref<const Eigen::VectorXd>& v, const ControlContext& context);

  const StackOptions options;
  const int nv;
  std::vector<std::vector<std::unique_ptr<Task>>> tasks;  // per level
  std::vector<StackLevel> levels;
  std::vector<std::unique_ptr<Constraint>> constraints;
  StackResult result;
  LevelObserver level_observer;

  NullSpaceChain chain;
  StackedConstraints stacked;  // of the current pass
  Relaxation relaxation;
  Eigen::VectorXd x_prev;    // (nv) the last level's solution in a pass
  Eigen::VectorXd x_normal;  // (nv) the fallback of the unrelaxed pass
};

void Stack::Impl::CheckConstraint(const Constraint& c) const {
  const Eigen::Index m = c.C().rows();
  const bool ok = (m == 0 || c.C().cols() == nv) && c.l().size() == m && c.u().size() == m &&
                  (c.lb().size() == 0 || c.lb().size() == nv) &&
                  (c.ub().size() == 0 || c.ub().size() == nv);
  if (!ok) {
    throw std::invalid_argument(
        "constraint '" + c.name() + "': expected C (m x " + std::to_string(nv) +
        "), l and u (m), lb and ub (" + std::to_string(nv) + " or empty); got C " +
        std::to_string(m) + " x " + std::to_string(c.C().cols()) + ", l " +
        std::to_string(c.l().size()) + ", u " + std::to_string(c.u().size()) + ", lb " +
        std::to_string(c.lb().size()) + ", ub " + std::to_string(c.ub().size()) +
        "; Update() must fill them");
  }
}

// The rows C, l, u of every active constraint (all, or the hard ones, or the
// hard ones then the relaxed rows R) stacked in the order they were added,
// and the intersection of their bounds (lb = max, ub = min). A row with
// l > u or a variable with lb > ub makes a level infeasible without calling
// its back-end.
void Stack::Impl::StackConstraints(ConstraintMode mode) {
  StackedConstraints& sc = stacked;
  const Relaxation& rx = relaxation;
  Eigen::Index m = 0;
  for (const auto& c : constraints) {
    if (!c->active() || (mode != ConstraintMode::kAll && Soft(*c))) continue;
    CheckConstraint(*c);
    m += c->C().rows();
  }
  if (mode == ConstraintMode::kHardPlusRelaxed) m += rx.R.rows();
  sc.C.resize(m, nv);
  sc.l.resize(m);
  sc.u.resize(m);
  sc.lb.setConstant(nv, -kInf);
  sc.ub.setConstant(nv, kInf);
  Eigen::Index row = 0;
  for (const auto& c : constraints) {
    if (!c->active() || (mode != ConstraintMode::kAll && Soft(*c))) continue;
    const Eigen::Index mc = c->C().rows();
    if (mc > 0) {
      sc.C.middleRows(row, mc) = c->C();
      sc.l.segment(row, mc) = c->l();
      sc.u.segment(row, mc) = c->u();
      row += mc;
    }
    if (c->lb().size() == nv) sc.lb = sc.lb.cwiseMax(c->lb());
    if (c->ub().size() == nv) sc.ub = sc.ub.cwiseMin(c->ub());
  }
  if (mode == ConstraintMode::kHardPlusRelaxed && rx.R.rows() > 0) {
    sc.C.bottomRows(rx.R.rows()) = rx.R;
    sc.l.tail(rx.R.rows()) = rx.rl;
    sc.u.tail(rx.R.rows()) = rx.ru;
  }
  sc.bounded.clear();
  for (int i = 0; i < nv; ++i) {
    if (std::isfinite(sc.lb(i)) || std::isfinite(sc.ub(i))) sc.bounded.push_back(i);
  }
}

void Stack::Impl::BuildRelaxableRows() {
  Relaxation& rx = relaxation;
  Eigen::Index m = 0;
  for (const auto& c : constraints) {
    if (!Soft(*c)) continue;
    CheckConstraint(*c);
    m += c->C().rows();
    if (HasFiniteEntry(c->lb()) || HasFiniteEntry(c->ub())) m += nv;
  }
  rx.R.setZero(m, nv);
  rx.rl.setConstant(m, -kInf);
  rx.ru.setConstant(m, kInf);
  rx.rmax.resize(m);
  Eigen::Index row = 0;
  for (const auto& c : constraints) {
    if (!Soft(*c)) continue;
    const Eigen::Index first = row;
    const Eigen::Index mc = c->C().rows();
    if (mc > 0) {
      rx.R.middleRows(row, mc) = c->C();
      rx.rl.segment(row, mc) = c->l();
      rx.ru.segment(row, mc) = c->u();
      row += mc;
    }
    if (HasFiniteEntry(c->lb()) || HasFiniteEntry(c->ub())) {
      rx.R.middleRows(row, nv).diagonal().setOnes();
      if (c->lb().size() == nv) rx.rl.segment(row, nv) = c->lb();
      if (c->ub().size() == nv) rx.ru.segment(row, nv) = c->ub();
      row += nv;
    }
    rx.rmax.segment(first, row - first).setConstant(c->relaxation_limit());
  }
}

// The back-end's certificate in the level's terms: rows of C as they are,
// the reduced problem's bound rows and the variables' bounds as m_in + i.
void Stack::Impl::MapInfeasibleRows(const QpSolution& sol, int k, std::vector<int>& rows) const {
  const int m_in = stacked.rows();
  rows.clear();
  for (const int r : sol.infeasible_rows) {
    rows.push_back(r < m_in || k == 0 ? r : m_in + stacked.bounded[r - m_in]);
  }
  for (const int i : sol.infeasible_bounds) rows.push_back(m_in + i);
  std::sort(rows.begin(), rows.end());
}

RunEnd Stack::Impl::SolveLevel(int k, LevelResult& lr) {
  StackLevel& lv = levels[k];
  LevelProblem& lp = lv.problem;
  const double eps = options.regularisation;
  BuildLevelProblem(lv.rows, stacked, chain, k, x_prev, eps, lp);
  lv.solver->Reserve(lp.qp.num_variables(), lp.qp.num_equalities(), lp.qp.num_inequalities());
  bool unconstrained = false;
  if (lv.shortcut.ShouldTry()) {
    unconstrained = lv.unconstrained.Solve(k, eps, options.solver.tolerance, lp);
    lv.shortcut.Record(unconstrained);
  }
  if (!unconstrained && !lp.hessian_built) BuildHessian(eps, lp);
  const QpSolution* sol = unconstrained ? nullptr : &lv.solver->Solve(lp.qp);
  lr.status = unconstrained ? SolverStatus::kSolved : sol->status;
  lr.iterations = unconstrained ? 0 : sol->iterations;
  const Eigen::VectorXd& y = unconstrained ? lv.unconstrained.y() : sol->x;
  const bool finite = y.size() == lp.n() && y.allFinite();
  const bool usable = finite && (lr.status == SolverStatus::kSolved ||
                                 lr.status == SolverStatus::kMaxIterations);
  if (usable) {
    if (level_observer) {
      if (!lp.hessian_built) BuildHessian(eps, lp);
      level_observer(k, lp.qp, y);
    }
    if (k == 0) {
      lv.x = y;
    } else {
      lv.x = x_prev;
      lv.x.noalias() += chain.basis(k) * y;
    }
    return lr.status == SolverStatus::kMaxIterations ? RunEnd::kMaxIter : RunEnd::kAllSolved;
  }
  if (lr.status == SolverStatus::kInfeasible) {
    MapInfeasibleRows(*sol, k, lr.infeasible_rows);
    return RunEnd::kInfeasible;
  }
  if (lr.status == SolverStatus::kSolved) lr.status = SolverStatus::kNumericalError;
  return RunEnd::kError;
}

RunEnd Stack::Impl::RunLevels() {
  for (LevelResult& lr : result.levels) ResetLevelResult(lr);
  for (int k = 0; k < static_cast<int>(levels.size()); ++k) {
    const Clock::time_point t0 = Clock::now();
    StackLevel& lv = levels[k];
    LevelResult& lr = result.levels[k];
    lr.skipped = false;
    if (k == 0) {
      chain.Start();
    } else {
      const StackLevel& up = levels[k - 1];
      double row_norm = 0.0;
      for (const TaskRows& rows : up.rows) {
        for (Eigen::Index i = 0; i < rows.A.rows(); ++i) row_norm = std::max(row_norm, rows.A.row(i).norm());
      }
      if (chain.free_directions(k - 1) > 0) {
        chain.Descend(k, row_norm, up.problem.AZ(), options.rank_tolerance);
      } else {
        chain.Descend(k, row_norm, Eigen::MatrixXd(), options.rank_tolerance);
      }
    }
    lr.equality_rank = chain.equality_rank(k);
    RunEnd end = RunEnd::kAllSolved;
    if (FindInconsistentBounds(stacked.l, stacked.u, stacked.lb, stacked.ub, lr.infeasible_rows)) {
      lr.status = SolverStatus::kInfeasible;
      end = RunEnd::kInfeasible;
    } else if (chain.free_directions(k) == 0) {
      // Fully determined by the levels above.
      lv.x = x_prev;
      lr.status = SolverStatus::kSolved;
    } else {
      end = SolveLevel(k, lr);
    }
    if (end == RunEnd::kAllSolved || end == RunEnd::kMaxIter) {
      x_prev = lv.x;
      lr.x = lv.x;
    }
    lr.time_us = MicrosecondsSince(t0);
    if (end != RunEnd::kAllSolved) return end;
  }
  return RunEnd::kAllSolved;
}

RunEnd Stack::Impl::SolveRelaxation() {
  const Clock::time_point t0 = Clock::now();
  Relaxation& rx = relaxation;
  LevelResult& lr = result.relaxation;
  ResetLevelResult(lr);
  lr.skipped = false;
  BuildRelaxableRows();
  StackConstraints(ConstraintMode::kHardOnly);
  const StackedConstraints& hard = stacked;
  const int m_r = static_cast<int>(rx.R.rows());
  const int m_h = hard.rows();
  QpProblem& p = rx.problem;
  p.Resize(nv + m_r, 0, m_h + m_r);
  p.H.diagonal().head(nv).setConstant(options.regularisation);
  p.H.diagonal().tail(m_r).setOnes();
  p.C.topLeftCorner(m_h, nv) = hard.C;
  p.l.head(m_h) = hard.l;
  p.u.head(m_h) = hard.u;
  p.C.bottomLeftCorner(m_r, nv) = rx.R;
  p.C.bottomRightCorner(m_r, m_r).diagonal().setConstant(-1.0);
  p.l.tail(m_r) = rx.rl;
  p.u.tail(m_r) = rx.ru;
  p.lb.head(nv) = hard.lb;
  p.ub.head(nv) = hard.ub;
  p.lb.tail(m_r) = -rx.rmax;
  p.ub.tail(m_r) = rx.rmax;
  RunEnd end = RunEnd::kAllSolved;
  if (FindInconsistentBounds(p.l, p.u, p.lb, p.ub, lr.infeasible_rows)) {
    lr.status = SolverStatus::kInfeasible;
    end = RunEnd::kInfeasible;
  } else {
    const QpSolution& sol = rx.solver->Solve(p);
    lr.status = sol.status;
    lr.iterations = sol.iterations;
    const bool finite = sol.x.size() == nv + m_r && sol.x.allFinite();
    if (sol.status == SolverStatus::kSolved && finite) {
      lr.x = sol.x;
      rx.x = sol.x.head(nv);
      rx.y.noalias() = rx.R * rx.x;
      const double tol = options.solver.tolerance;
      for (int i = 0; i < m_r; ++i) {
        const double margin = 10.0 * tol * std::max(1.0, std::abs(rx.y(i)));
        if (rx.y(i) < rx.rl(i)) rx.rl(i) = rx.y(i) - margin;
        if (rx.y(i) > rx.ru(i)) rx.ru(i) = rx.y(i) + margin;
      }
    } else if (sol.status == SolverStatus::kInfeasible) {
      lr.infeasible_rows.assign(sol.infeasible_rows.begin(), sol.infeasible_rows.end());
      end = RunEnd::kInfeasible;
    } else if (sol.status == SolverStatus::kMaxIterations) {
      end = RunEnd::kMaxIter;
    } else {
      if (lr.status == SolverStatus::kSolved) lr.status = SolverStatus::kNumericalError;
      end = RunEnd::kError;
    }
  }
  lr.time_us = MicrosecondsSince(t0);
  return end;
}

StackStatus Stack::Impl::Relax() {
  int last_stage = 0;
  for (const auto& c : constraints) {
    if (c->active()) last_stage = std::max(last_stage, c->relaxation_stage());
  }
  if (last_stage == 0) return StackStatus::kInfeasible;
  x_normal = x_prev;
  result.relaxation_tried = true;
  for (int k = 0; k < static_cast<int>(levels.size()); ++k) {
    if (result.levels[k].status != SolverStatus::kInfeasible) continue;
    result.infeasible_level = k;
    result.infeasible_rows = result.levels[k].infeasible_rows;
    break;
  }
  RunEnd relax_end = RunEnd::kInfeasible;
  for (int stage = 1; stage <= last_stage && relax_end == RunEnd::kInfeasible; ++stage) {
    bool any = false;
    for (const auto& c : constraints) any |= c->active() && c->relaxation_stage() == stage;
    if (!any) continue;
    relaxation.stage = stage;
    relax_end = SolveRelaxation();
  }
  for (const auto& c : constraints) {
    if (Soft(*c)) result.relaxed_constraints.push_back(c->name());
  }
  StackStatus status;
  if (relax_end == RunEnd::kAllSolved) {
    StackConstraints(ConstraintMode::kHardPlusRelaxed);
    x_prev = relaxation.x;
    status = ToStackStatus(RunLevels(), StackStatus::kRelaxed);
  } else {
    // The relaxation itself failed: keep the unrelaxed pass's fallback.
    x_prev = x_normal;
    status = relax_end == RunEnd::kError ? StackStatus::kError : StackStatus::kInfeasible;
  }
  relaxation.stage = 0;
  return status;
}

void Stack::Impl::BuildAllTaskRows(const Eigen::Ref<const Eigen::VectorXd>& v,
                                   const ControlContext& context) {
  for (std::size_t k = 0; k < levels.size(); ++k) {
    StackLevel& lv = levels[k];
    for (std::size_t t = 0; t < tasks[k].size(); ++t) {
      const Task& task = *tasks[k][t];
      if (task.config().active && !task.config().disabled_joints.empty()) {
        if (!lv.mapped[t] || lv.dofs[t].size() != task.config().disabled_joints.size()) {
          throw std::logic_error("task '" + task.name() +
                                 "' has disabled_joints that were never mapped to dofs; "
                                 "call Stack::Solve(robot, context) instead of SolveUpdated");
        }
      }
      BuildTaskRows(task, lv.dofs[t], v, context, lv.rows[t]);
      if (lv.rows[t].rows() > 0 && lv.rows[t].A.cols() != nv) {
        throw std::invalid_argument("task '" + task.name() + "': jacobian has " +
                                    std::to_string(lv.rows[t].A.cols()) +
                                    " columns, the stack has nv = " + std::to_string(nv));
      }
    }
  }
}

Stack::Stack(StackOptions options, int nv) {
  if (nv <= 0) throw std::invalid_argument("Stack: nv must be > 0, got " + std::to_string(nv));
  if (!(options.regularisation >= 0.0)) {
    throw std::invalid_argument("Stack: regularisation must be >= 0, got " +
                                std::to_string(options.regularisation));
  }
  if (!(options.rank_tolerance > 0.0)) {
    throw std::invalid_argument("Stack: rank_tolerance must be > 0, got " +
                                std::to_string(options.rank_tolerance));
  }
  impl_ = std::make_unique<Impl>(std::move(options), nv);
  impl_->result.x = Eigen::VectorXd::Zero(nv);
  impl_->x_prev = Eigen::VectorXd::Zero(nv);
  impl_->x_normal = Eigen::VectorXd::Zero(nv);
  impl_->relaxation.x = Eigen::VectorXd::Zero(nv);
}

Stack::~Stack() = default;

void Stack::AddLevel(std::vector<std::unique_ptr<Task>> tasks) {
  Impl& im = *impl_;
  if (tasks.empty()) {
    throw std::invalid_argument("Stack::AddLevel: level " + std::to_string(im.levels.size()) +
                                " has no tasks; give every level at least one task");
  }
  for (const auto& t : tasks) {
    if (!t) throw std::invalid_argument("Stack::AddLevel: a task is null");
  }
  StackLevel lv;
  lv.solver = MakeQpSolver(im.options.solver);
  lv.rows.resize(tasks.size());
  lv.dofs.resize(tasks.size());
  lv.mapped.assign(tasks.size(), 0);
  lv.x = Eigen::VectorXd::Zero(im.nv);
  im.levels.push_back(std::move(lv));
  im.tasks.push_back(std::move(tasks));
  im.chain.AddLevel();
  LevelResult lr;
  lr.x = Eigen::VectorXd::Zero(im.nv);
  im.result.levels.push_back(std::move(lr));
}

void Stack::AddConstraint(std::unique_ptr<Constraint> constraint) {
  if (!constraint) throw std::invalid_argument("Stack::AddConstraint: the constraint is null");
  if (constraint->relaxable() && !impl_->relaxation.solver) {
    impl_->relaxation.solver = MakeQpSolver(impl_->options.solver);
  }
  impl_->constraints.push_back(std::move(constraint));
}

int Stack::num_levels() const { return static_cast<int>(impl_->tasks.size()); }

const std::vector<std::vector<std::unique_ptr<Task>>>& Stack::levels() const {
  return impl_->tasks;
}

const std::vector<std::unique_ptr<Constraint>>& Stack::constraints() const {
  return impl_->constraints;
}

const StackResult& Stack::result() const { return impl_->result; }

void Stack::SetLevelObserver(LevelObserver observer) {
  impl_->level_observer = std::move(observer);
}

Task* Stack::FindTask(const std::string& name) {
  for (auto& level : impl_->tasks) {
    for (auto& t : level) {
      if (t->name() == name) return t.get();
    }
  }
  return nullptr;
}

Constraint* Stack::FindConstraint(const std::string& name) {
  for (auto& c : impl_->constraints) {
    if (c->name() == name) return c.get();
  }
  return nullptr;
}

const StackResult& Stack::Solve(const model::RobotModel& robot, const ControlContext& context) {
  const Clock::time_point t0 = Clock::now();
  Impl& im = *impl_;
  for (std::size_t k = 0; k < im.tasks.size(); ++k) {
    StackLevel& lv = im.levels[k];
    for (std::size_t t = 0; t < im.tasks[k].size(); ++t) {
      Task& task = *im.tasks[k][t];
      // Inactive tasks are updated too (they contribute no rows): a task may
      // need to see its deactivation, e.g. ContactTask re-captures its
      // reference when it is switched on again.
      task.Update(robot, context);
      // disabled_joints are fixed once loaded: their dofs are found once.
      if (!lv.mapped[t]) {
        MapJointsToDofs(task.config().disabled_joints, robot, lv.dofs[t]);
        lv.mapped[t] = 1;
      }
    }
  }
  // Inactive constraints too: what they predict is reported either way
  // (the torques of a motion without the torque limits), and their filters
  // see every tick.
  for (auto& c : im.constraints) c->Update(robot, context);
  SolveUpdated(robot.v(), context);
  im.result.time_us = MicrosecondsSince(t0);
  return im.result;
}

const StackResult& Stack::SolveUpdated(const Eigen::Ref<const Eigen::VectorXd>& v,
                                       const ControlContext& context) {
  const Clock::time_point t0 = Clock::now();
  Impl& im = *impl_;
  StackResult& result = im.result;
  im.BuildAllTaskRows(v, context);  // the same for every pass
  result.relaxed_constraints.clear();
  result.relaxation_tried = false;
  result.infeasible_level = -1;
  result.infeasible_rows.clear();
  ResetLevelResult(result.relaxation);
  result.relaxation.skipped = true;

  im.StackConstraints(ConstraintMode::kAll);
  im.x_prev.setZero();
  const RunEnd end = im.RunLevels();
  result.status = end == RunEnd::kInfeasible ? im.Relax() : ToStackStatus(end, StackStatus::kSolved);
  result.x = im.x_prev;
  for (std::size_t k = 0; k < im.levels.size(); ++k) {
    double residual = 0.0;
    for (const TaskRows& rows : im.levels[k].rows) residual += rows.Residual(result.x);
    result.levels[k].residual = residual;
  }
  result.time_us = MicrosecondsSince(t0);
  return result;
}

}  // namespace wbc::controllers
