#include "planner/feasibility_checker.h"

#include <algorithm>

#include "planner/plan_report.h"
#include "planner/planner.h"

namespace wbc::planner {

FeasibilityChecker::FeasibilityChecker(std::unique_ptr<model::RobotModel> robot, PlanConfig plan,
                                       Publish publish, OnInfeasible on_infeasible)
    : robot_(std::move(robot)), publish_(std::move(publish)), on_infeasible_(on_infeasible) {
  for (const auto& level : plan.levels)
    for (const PlanTask& t : level)
      if (t.type == PlanTask::Type::kPosition) tasks_.push_back(t.name);
  problem_ = std::make_unique<PlanProblem>(robot_.get(), std::move(plan));
  planner_ = std::make_unique<Planner>(problem_.get());
  thread_ = std::thread(&FeasibilityChecker::Run, this);
}

FeasibilityChecker::~FeasibilityChecker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

bool FeasibilityChecker::Checks(const std::string& task) const {
  return std::find(tasks_.begin(), tasks_.end(), task) != tasks_.end();
}

bool FeasibilityChecker::Request(std::vector<Target> targets, int64_t reference_utime) {
  if (targets.empty()) return false;
  for (const Target& t : targets)
    if (!Checks(t.task)) return false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = Job{std::move(targets), reference_utime};
  }
  wake_.notify_one();
  return true;
}

void FeasibilityChecker::Run() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      job = *pending_;
      pending_.reset();
    }
    publish_(Check(job));
  }
}

wbc::plan_check_t FeasibilityChecker::Check(const Job& job) {
  std::vector<Eigen::Vector3d> previous;
  wbc::plan_check_t out{};
  for (const Target& t : job.targets) {
    previous.push_back(problem_->PositionTarget(t.task));
    problem_->SetPositionTarget(t.task, t.position);
    out.task += (out.task.empty() ? "" : ",") + t.task;
  }
  // Warm from the last answer: the robot near where the previous reference
  // left it.
  const PlanResult r = planner_->Solve(/*warm=*/true);
  out.reference_utime = job.reference_utime;
  out.solved = r.solved;
  out.feasible = r.met;
  for (const LevelResult& l : r.levels) {
    out.max_residual = std::max(out.max_residual, l.max_residual);
    out.iterations += l.iterations;
    out.status = l.status;
    if (!l.solved) break;
  }
  for (const Binding& b : BindingJoints(*problem_, r))
    out.binding.push_back(robot_->joint_names()[b.joint]);
  out.num_binding = static_cast<int32_t>(out.binding.size());
  out.solve_time_ms = r.time_ms;
  if (!out.feasible && on_infeasible_ == OnInfeasible::kRevertTargets)
    for (size_t i = 0; i < job.targets.size(); ++i) problem_->SetPositionTarget(job.targets[i].task, previous[i]);
  return out;
}

}  // namespace wbc::planner
