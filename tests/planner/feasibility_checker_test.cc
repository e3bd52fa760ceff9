// The daemon's feasibility check on its own thread: answers for a reachable
// and an unreachable hand target, each with the reference's utime.

#include <chrono>
#include <condition_variable>
#include <mutex>

#include <catch2/catch.hpp>

#include "planner/feasibility_checker.h"
#include "model/robot_description.h"

namespace {

using wbc::planner::FeasibilityChecker;

struct Answers {
  std::mutex mutex;
  std::condition_variable arrived;
  std::vector<wbc::plan_check_t> checks;

  // The answer to reference_utime, waiting up to timeout_s.
  std::optional<wbc::plan_check_t> WaitFor(int64_t utime, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      for (const auto& c : checks)
        if (c.reference_utime == utime) return c;
      if (arrived.wait_until(lock, deadline) == std::cv_status::timeout) return std::nullopt;
    }
  }
};

}  // namespace

TEST_CASE("The feasibility checker answers on its own thread: a hand 5 cm down yes, 1 m ahead no") {
  const std::string src = WBC_SOURCE_DIR;
  auto description = wbc::model::LoadRobotDescription(src + "/model/coman/coman.urdf", src + "/model/coman/coman.srdf");
  auto plan = wbc::planner::LoadPlanFile(src + "/controllers/config/coman_feasibility_plan.yaml", description);
  auto robot = std::make_unique<wbc::model::RobotModel>(description, src + "/mjcf/coman_scene.xml");
  // Where the left hand is at home.
  robot->Update(robot->Keyframe("home"), Eigen::VectorXd::Zero(robot->nv()));
  const Eigen::Vector3d hand = robot->FramePose(robot->FrameIndex("l_wrist")).translation();
  Answers answers;
  FeasibilityChecker checker(std::move(robot), plan, [&](const wbc::plan_check_t& c) {
    std::lock_guard<std::mutex> lock(answers.mutex);
    answers.checks.push_back(c);
    answers.arrived.notify_all();
  });
  REQUIRE_FALSE(checker.Request("waist_upright", hand, 1));  // not a Position task
  REQUIRE_FALSE(checker.Request("no_such_task", hand, 1));

  REQUIRE(checker.Request("left_wrist", hand + Eigen::Vector3d(0, 0, -0.05), 10));
  const auto down = answers.WaitFor(10, 30.0);
  REQUIRE(down.has_value());
  CHECK(down->task == "left_wrist");
  CHECK(down->solved);
  CHECK(down->feasible);
  CHECK(down->max_residual <= 1e-3);

  REQUIRE(checker.Request("left_wrist", hand + Eigen::Vector3d(1.0, 0, 0), 11));
  const auto ahead = answers.WaitFor(11, 30.0);
  REQUIRE(ahead.has_value());
  CHECK_FALSE(ahead->feasible);
  CHECK(ahead->max_residual > 0.1);  // the arm's reach falls far short
}
