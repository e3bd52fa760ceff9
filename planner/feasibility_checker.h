#pragma once
// wbcd's question to the planner, on a thread of its own: is a Cartesian
// reference statically feasible (plan_check_t.lcm says what is checked)?
// The tick never waits for it and never touches its model: the checker has
// its own RobotModel, plan and planner; Request only copies the target into
// a one-slot mailbox (a newer request replaces one not yet started), and
// the answer goes to `publish` from the checker's thread.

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

  // Starts the thread. Throws what PlanProblem's constructor throws.
  FeasibilityChecker(std::unique_ptr<model::RobotModel> robot, PlanConfig plan, Publish publish);
  // Stops the thread after the solve in progress.
  ~FeasibilityChecker();
  FeasibilityChecker(const FeasibilityChecker&) = delete;
  FeasibilityChecker& operator=(const FeasibilityChecker&) = delete;

  // True when the plan has a Position task named `task`: then its target
  // becomes `target_world` and a check is queued (answered with
  // reference_utime). False: not a task the plan checks.
  bool Request(const std::string& task, const Eigen::Vector3d& target_world, int64_t reference_utime);

  // The plan's Position task names.
  const std::vector<std::string>& tasks() const { return tasks_; }

 private:
  struct Job {
    std::string task;
    Eigen::Vector3d target;
    int64_t reference_utime;
  };
  void Run();
  wbc::plan_check_t Check(const Job& job);

  std::unique_ptr<model::RobotModel> robot_;
  std::unique_ptr<PlanProblem> problem_;
  std::unique_ptr<Planner> planner_;
  Publish publish_;
  std::vector<std::string> tasks_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace wbc::planner
