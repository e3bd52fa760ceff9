#include "planner/feasibility_checker.h"

#include <algorithm>

#include "planner/plan_report.h"
#include "planner/planner.h"

namespace wbc::planner {

FeasibilityChecker::FeasibilityChecker(std::unique_ptr<model::RobotModel> robot, PlanConfig plan,
                                       Publish publish)
    : robot_(std::move(robot)), publish_(std::move(publish)) {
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

bool FeasibilityChecker::Request(const std::string& task, const Eigen::Vector3d& target_world,
                                 int64_t reference_utime) {
  if (std::find(tasks_.begin(), tasks_.end(), task) == tasks_.end()) return false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = Job{task, target_world, reference_utime};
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
  problem_->SetPositionTarget(job.task, job.target);
  // Warm from the last answer: the robot near where the previous reference
  // left it.
  const PlanResult r = planner_->Solve(/*warm=*/true);
  wbc::plan_check_t out{};
  out.reference_utime = job.reference_utime;
  out.task = job.task;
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
  return out;
}

}  // namespace wbc::planner
