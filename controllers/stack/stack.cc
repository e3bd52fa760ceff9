#include "controllers/stack/stack.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Eigen/QR>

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
  kHardOnly,         // the non-relaxable ones (the relaxation level)
  kHardPlusRelaxed,  // the non-relaxable ones, then the relaxed rows R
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
bool FindInconsistentBounds(const QpProblem& p, std::vector<int>& rows) {
  const int m_in = p.num_inequalities();
  for (int i = 0; i < m_in; ++i) {
    if (p.l(i) > p.u(i)) rows.push_back(i);
  }
  for (int i = 0; i < p.num_variables(); ++i) {
    if (p.lb(i) > p.ub(i)) rows.push_back(m_in + i);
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

struct Stack::Impl {
  struct Level {
    std::vector<TaskRows> rows;          // per task
    std::vector<std::vector<int>> dofs;  // per task: columns of its disabled joints
    std::vector<char> mapped;            // per task: dofs filled by Solve(robot)
    QpProblem problem;
    std::unique_ptr<QpSolver> solver;
    Eigen::MatrixXd S_T;  // (nv x m) optimality rows of the higher levels, transposed
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;  // of S_T
    Eigen::MatrixXd Q;          // (nv x nv) the QR's orthogonal factor
    Eigen::VectorXd workspace;  // (nv)
    Eigen::VectorXd x;          // (nv) x_k*
  };

  explicit Impl(Stack* owner) : s(owner) {}

  void StackConstraints(ConstraintMode mode);
  void BuildRelaxableRows();
  void BuildLevelProblem(int k, LevelResult& lr);
  RunEnd RunLevels();
  // Solves the relaxation level; on success widens rl, ru. Returns the end.
  RunEnd SolveRelaxation();
  void CheckConstraint(const Constraint& c) const;

  Stack* s;
  std::vector<Level> levels;
  // The constraints of the current pass: C (m_in x nv), l, u (m_in), lb, ub (nv).
  Eigen::MatrixXd C;
  Eigen::VectorXd l, u, lb, ub;
  // The relaxable rows R (m_r x nv) with (widened) bounds rl, ru (m_r).
  Eigen::MatrixXd R;
  Eigen::VectorXd rl, ru, y;
  std::unique_ptr<QpSolver> relax_solver;
  QpProblem relax_problem;
  Eigen::VectorXd x_relax;   // (nv)
  Eigen::VectorXd x_prev;    // (nv) the last level's solution in a pass
  Eigen::VectorXd x_normal;  // (nv) the fallback of the unrelaxed pass
};

void Stack::Impl::CheckConstraint(const Constraint& c) const {
  const int nv = s->nv_;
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

void Stack::Impl::StackConstraints(ConstraintMode mode) {
  const int nv = s->nv_;
  Eigen::Index m = 0;
  for (const auto& c : s->constraints_) {
    if (!c->active() || (mode != ConstraintMode::kAll && c->relaxable())) continue;
    CheckConstraint(*c);
    m += c->C().rows();
  }
  if (mode == ConstraintMode::kHardPlusRelaxed) m += R.rows();
  C.resize(m, nv);
  l.resize(m);
  u.resize(m);
  lb.setConstant(nv, -kInf);
  ub.setConstant(nv, kInf);
  Eigen::Index row = 0;
  for (const auto& c : s->constraints_) {
    if (!c->active() || (mode != ConstraintMode::kAll && c->relaxable())) continue;
    const Eigen::Index mc = c->C().rows();
    if (mc > 0) {
      C.middleRows(row, mc) = c->C();
      l.segment(row, mc) = c->l();
      u.segment(row, mc) = c->u();
      row += mc;
    }
    if (c->lb().size() == nv) lb = lb.cwiseMax(c->lb());
    if (c->ub().size() == nv) ub = ub.cwiseMin(c->ub());
  }
  if (mode == ConstraintMode::kHardPlusRelaxed && R.rows() > 0) {
    C.bottomRows(R.rows()) = R;
    l.tail(R.rows()) = rl;
    u.tail(R.rows()) = ru;
  }
}

void Stack::Impl::BuildRelaxableRows() {
  const int nv = s->nv_;
  Eigen::Index m = 0;
  for (const auto& c : s->constraints_) {
    if (!c->active() || !c->relaxable()) continue;
    CheckConstraint(*c);
    m += c->C().rows();
    if (HasFiniteEntry(c->lb()) || HasFiniteEntry(c->ub())) m += nv;
  }
  R.setZero(m, nv);
  rl.setConstant(m, -kInf);
  ru.setConstant(m, kInf);
  Eigen::Index row = 0;
  for (const auto& c : s->constraints_) {
    if (!c->active() || !c->relaxable()) continue;
    const Eigen::Index mc = c->C().rows();
    if (mc > 0) {
      R.middleRows(row, mc) = c->C();
      rl.segment(row, mc) = c->l();
      ru.segment(row, mc) = c->u();
      row += mc;
    }
    if (HasFiniteEntry(c->lb()) || HasFiniteEntry(c->ub())) {
      R.middleRows(row, nv).diagonal().setOnes();
      if (c->lb().size() == nv) rl.segment(row, nv) = c->lb();
      if (c->ub().size() == nv) ru.segment(row, nv) = c->ub();
      row += nv;
    }
  }
}

void Stack::Impl::BuildLevelProblem(int k, LevelResult& lr) {
  const int nv = s->nv_;
  Level& lv = levels[k];
  Eigen::Index m_opt = 0;
  for (int j = 0; j < k; ++j) {
    for (const TaskRows& rows : levels[j].rows) m_opt += rows.rows();
  }
  int rank = 0;
  if (m_opt > 0) {
    lv.S_T.resize(nv, m_opt);
    Eigen::Index col = 0;
    for (int j = 0; j < k; ++j) {
      for (const TaskRows& rows : levels[j].rows) {
        if (rows.rows() == 0) continue;
        lv.S_T.middleCols(col, rows.rows()) = rows.A.transpose();
        col += rows.rows();
      }
    }
    lv.qr.compute(lv.S_T);
    rank = static_cast<int>(lv.qr.rank());
  }
  lr.equality_rank = rank;

  QpProblem& p = lv.problem;
  p.Resize(nv, rank, static_cast<int>(C.rows()));
  for (const TaskRows& rows : lv.rows) {
    if (rows.rows() == 0) continue;
    p.H.noalias() += rows.A.transpose() * rows.A;
    p.g.noalias() -= rows.A.transpose() * rows.b;
  }
  p.H.diagonal().array() += s->options_.regularisation;
  if (rank > 0) {
    lv.Q.resize(nv, nv);
    lv.workspace.resize(nv);
    lv.qr.householderQ().evalTo(lv.Q, lv.workspace);
    p.A_eq = lv.Q.leftCols(rank).transpose();
    p.b_eq.noalias() = p.A_eq * x_prev;
  }
  p.C = C;
  p.l = l;
  p.u = u;
  p.lb = lb;
  p.ub = ub;
}

RunEnd Stack::Impl::RunLevels() {
  const int nv = s->nv_;
  StackResult& result = s->result_;
  for (LevelResult& lr : result.levels) ResetLevelResult(lr);
  for (int k = 0; k < static_cast<int>(levels.size()); ++k) {
    const Clock::time_point t0 = Clock::now();
    Level& lv = levels[k];
    LevelResult& lr = result.levels[k];
    lr.skipped = false;
    BuildLevelProblem(k, lr);
    RunEnd end = RunEnd::kAllSolved;
    if (FindInconsistentBounds(lv.problem, lr.infeasible_rows)) {
      lr.status = SolverStatus::kInfeasible;
      end = RunEnd::kInfeasible;
    } else if (lr.equality_rank == nv) {
      // Fully determined by the levels above.
      lv.x = x_prev;
      lr.status = SolverStatus::kSolved;
    } else {
      const QpSolution& sol = lv.solver->Solve(lv.problem);
      lr.status = sol.status;
      lr.iterations = sol.iterations;
      const bool finite = sol.x.size() == nv && sol.x.allFinite();
      if (sol.status == SolverStatus::kSolved && finite) {
        lv.x = sol.x;
      } else if (sol.status == SolverStatus::kMaxIterations && finite) {
        lv.x = sol.x;
        end = RunEnd::kMaxIter;
      } else if (sol.status == SolverStatus::kInfeasible) {
        lr.infeasible_rows.assign(sol.infeasible_rows.begin(), sol.infeasible_rows.end());
        end = RunEnd::kInfeasible;
      } else {
        if (lr.status == SolverStatus::kSolved) lr.status = SolverStatus::kNumericalError;
        end = RunEnd::kError;
      }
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
  const int nv = s->nv_;
  LevelResult& lr = s->result_.relaxation;
  ResetLevelResult(lr);
  lr.skipped = false;
  BuildRelaxableRows();
  StackConstraints(ConstraintMode::kHardOnly);
  const int m_r = static_cast<int>(R.rows());
  const int m_h = static_cast<int>(C.rows());
  QpProblem& p = relax_problem;
  p.Resize(nv + m_r, 0, m_h + m_r);
  p.H.diagonal().head(nv).setConstant(s->options_.regularisation);
  p.H.diagonal().tail(m_r).setOnes();
  p.C.topLeftCorner(m_h, nv) = C;
  p.l.head(m_h) = l;
  p.u.head(m_h) = u;
  p.C.bottomLeftCorner(m_r, nv) = R;
  p.C.bottomRightCorner(m_r, m_r).diagonal().setConstant(-1.0);
  p.l.tail(m_r) = rl;
  p.u.tail(m_r) = ru;
  p.lb.head(nv) = lb;
  p.ub.head(nv) = ub;
  RunEnd end = RunEnd::kAllSolved;
  if (FindInconsistentBounds(p, lr.infeasible_rows)) {
    lr.status = SolverStatus::kInfeasible;
    end = RunEnd::kInfeasible;
  } else {
    const QpSolution& sol = relax_solver->Solve(p);
    lr.status = sol.status;
    lr.iterations = sol.iterations;
    const bool finite = sol.x.size() == nv + m_r && sol.x.allFinite();
    if (sol.status == SolverStatus::kSolved && finite) {
      lr.x = sol.x;
      x_relax = sol.x.head(nv);
      y.noalias() = R * x_relax;
      const double tol = s->options_.solver.tolerance;
      for (int i = 0; i < m_r; ++i) {
        const double margin = 10.0 * tol * std::max(1.0, std::abs(y(i)));
        if (y(i) < rl(i)) rl(i) = y(i) - margin;
        if (y(i) > ru(i)) ru(i) = y(i) + margin;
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

Stack::Stack(StackOptions options, int nv)
    : options_(std::move(options)), nv_(nv), impl_(std::make_unique<Impl>(this)) {
  if (nv_ <= 0) throw std::invalid_argument("Stack: nv must be > 0, got " + std::to_string(nv_));
  if (!(options_.regularisation >= 0.0)) {
    throw std::invalid_argument("Stack: regularisation must be >= 0, got " +
                                std::to_string(options_.regularisation));
  }
  if (!(options_.rank_tolerance > 0.0)) {
    throw std::invalid_argument("Stack: rank_tolerance must be > 0, got " +
                                std::to_string(options_.rank_tolerance));
  }
  result_.x = Eigen::VectorXd::Zero(nv_);
  impl_->x_prev = Eigen::VectorXd::Zero(nv_);
  impl_->x_normal = Eigen::VectorXd::Zero(nv_);
  impl_->x_relax = Eigen::VectorXd::Zero(nv_);
}

Stack::~Stack() = default;

void Stack::AddLevel(std::vector<std::unique_ptr<Task>> tasks) {
  if (tasks.empty()) {
    throw std::invalid_argument("Stack::AddLevel: level " + std::to_string(levels_.size()) +
                                " has no tasks; give every level at least one task");
  }
  for (const auto& t : tasks) {
    if (!t) throw std::invalid_argument("Stack::AddLevel: a task is null");
  }
  Impl::Level lv;
  lv.solver = MakeQpSolver(options_.solver);
  lv.rows.resize(tasks.size());
  lv.dofs.resize(tasks.size());
  lv.mapped.assign(tasks.size(), 0);
  lv.qr.setThreshold(options_.rank_tolerance);
  lv.x = Eigen::VectorXd::Zero(nv_);
  impl_->levels.push_back(std::move(lv));
  levels_.push_back(std::move(tasks));
  LevelResult lr;
  lr.x = Eigen::VectorXd::Zero(nv_);
  result_.levels.push_back(std::move(lr));
}

void Stack::AddConstraint(std::unique_ptr<Constraint> constraint) {
  if (!constraint) throw std::invalid_argument("Stack::AddConstraint: the constraint is null");
  if (constraint->relaxable() && !impl_->relax_solver) {
    impl_->relax_solver = MakeQpSolver(options_.solver);
  }
  constraints_.push_back(std::move(constraint));
}

int Stack::num_levels() const { return static_cast<int>(levels_.size()); }

Task* Stack::FindTask(const std::string& name) {
  for (auto& level : levels_) {
    for (auto& t : level) {
      if (t->name() == name) return t.get();
    }
  }
  return nullptr;
}

Constraint* Stack::FindConstraint(const std::string& name) {
  for (auto& c : constraints_) {
    if (c->name() == name) return c.get();
  }
  return nullptr;
}

const StackResult& Stack::Solve(const model::RobotModel& robot, const ControlContext& context) {
  const Clock::time_point t0 = Clock::now();
  for (int k = 0; k < num_levels(); ++k) {
    Impl::Level& lv = impl_->levels[k];
    for (int t = 0; t < static_cast<int>(levels_[k].size()); ++t) {
      Task& task = *levels_[k][t];
      // Inactive tasks are updated too (they contribute no rows): a task may
      // need to see its deactivation, e.g. ContactTask re-captures its
      // reference when it is switched on again.
      task.Update(robot, context);
      MapJointsToDofs(task.config().disabled_joints, robot, lv.dofs[t]);
      lv.mapped[t] = 1;
    }
  }
  for (auto& c : constraints_) {
    if (c->active()) c->Update(robot, context);
  }
  SolveUpdated(robot.v(), context);
  result_.time_us = MicrosecondsSince(t0);
  return result_;
}

const StackResult& Stack::SolveUpdated(const Eigen::Ref<const Eigen::VectorXd>& v,
                                       const ControlContext& context) {
  const Clock::time_point t0 = Clock::now();
  Impl& im = *impl_;
  // Rows of every task, the same for every pass.
  for (int k = 0; k < num_levels(); ++k) {
    Impl::Level& lv = im.levels[k];
    for (int t = 0; t < static_cast<int>(levels_[k].size()); ++t) {
      const Task& task = *levels_[k][t];
      if (task.config().active && !task.config().disabled_joints.empty()) {
        if (!lv.mapped[t] || lv.dofs[t].size() != task.config().disabled_joints.size()) {
          throw std::logic_error("task '" + task.name() +
                                 "' has disabled_joints that were never mapped to dofs; "
                                 "call Stack::Solve(robot, context) instead of SolveUpdated");
        }
      }
      BuildTaskRows(task, lv.dofs[t], v, context, lv.rows[t]);
      if (lv.rows[t].rows() > 0 && lv.rows[t].A.cols() != nv_) {
        throw std::invalid_argument("task '" + task.name() + "': jacobian has " +
                                    std::to_string(lv.rows[t].A.cols()) +
                                    " columns, the stack has nv = " + std::to_string(nv_));
      }
    }
  }

  result_.relaxed_constraints.clear();
  result_.relaxation_tried = false;
  ResetLevelResult(result_.relaxation);
  result_.relaxation.skipped = true;

  im.StackConstraints(ConstraintMode::kAll);
  im.x_prev.setZero();
  RunEnd end = im.RunLevels();
  StackStatus status = ToStackStatus(end, StackStatus::kSolved);

  if (end == RunEnd::kInfeasible) {
    bool any_relaxable = false;
    for (const auto& c : constraints_) any_relaxable |= c->active() && c->relaxable();
    if (any_relaxable) {
      im.x_normal = im.x_prev;
      result_.relaxation_tried = true;
      for (const auto& c : constraints_) {
        if (c->active() && c->relaxable()) result_.relaxed_constraints.push_back(c->name());
      }
      const RunEnd relax_end = im.SolveRelaxation();
      if (relax_end == RunEnd::kAllSolved) {
        im.StackConstraints(ConstraintMode::kHardPlusRelaxed);
        im.x_prev = im.x_relax;
        end = im.RunLevels();
        status = ToStackStatus(end, StackStatus::kRelaxed);
      } else {
        // The relaxation itself failed: keep the unrelaxed pass's fallback.
        im.x_prev = im.x_normal;
        status = relax_end == RunEnd::kError ? StackStatus::kError : StackStatus::kInfeasible;
      }
    }
  }

  result_.x = im.x_prev;
  result_.status = status;
  for (int k = 0; k < num_levels(); ++k) {
    double residual = 0.0;
    for (const TaskRows& rows : im.levels[k].rows) residual += rows.Residual(result_.x);
    result_.levels[k].residual = residual;
  }
  result_.time_us = MicrosecondsSince(t0);
  return result_;
}

}  // namespace wbc::controllers
