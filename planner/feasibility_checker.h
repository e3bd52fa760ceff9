#pragma once
// wbcd's question to the planner, on a thread of its own: is a Cartesian
// reference statically feasible (plan_check_t.lcm says what is checked)?
// The tick never waits for it and never touches its model: the checker has
// its own RobotModel, plan and planner; Request only copies the targets
// into a one-slot mailbox (a newer request replaces one not yet started),
// and the answer goes to `publish` from the checker's thread.

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <Eigen/Core>

#include "model/robot_model.h"
#include "planner/plan_config.h"
#include "wbc/plan_check_t.hpp"

namespace wbc::planner {

class PlanProblem;
class Planner;


class FeasibilityChecker {
 public:
  using Publish = std::function<void(const wbc::plan_check_t&)>;
  // A Position task's target, world, m.
  struct Target {
    std::string task;
    Eigen::Vector3d position;
  };
  // What an infeasible check leaves as the tasks' targets for the next
  // checks: the references run anyway (advice), or they are refused and
  // the robot keeps its previous targets (a gate).
  enum class OnInfeasible { kKeepTargets, kRevertTargets };

  // Starts the thread. Throws what PlanProblem's constructor throws.
  FeasibilityChecker(std::unique_ptr<model::RobotModel> robot, PlanConfig plan, Publish publish,
                     OnInfeasible on_infeasible = OnInfeasible::kKeepTargets);
  // Stops the thread after the solve in progress.
  ~FeasibilityChecker();
  FeasibilityChecker(const FeasibilityChecker&) = delete;
  FeasibilityChecker& operator=(const FeasibilityChecker&) = delete;

  // True when the plan has a Position task named `task`.
  bool Checks(const std::string& task) const;

  // Queues one check of all `targets` together (a motion of several tasks
  // at once: each alone may be infeasible, as a squat's hands without its
  // waist), answered with reference_utime and the tasks' names joined by
  // commas. False, queueing nothing, when a task is not one the plan
  // checks or there is none.
  bool Request(std::vector<Target> targets, int64_t reference_utime);

  // The plan's Position task names.
  const std::vector<std::string>& tasks() const { return tasks_; }

 private:
  struct Job {
    std::vector<Target> targets;
    int64_t reference_utime;
  };
  void Run();
  wbc::plan_check_t Check(const Job& job);

  std::unique_ptr<model::RobotModel> robot_;
  std::unique_ptr<PlanProblem> problem_;
  std::unique_ptr<Planner> planner_;
  Publish publish_;
  OnInfeasible on_infeasible_;
  std::vector<std::string> tasks_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace wbc::planner
