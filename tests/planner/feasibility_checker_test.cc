// The daemon's feasibility check on its own thread: answers for a reachable
// and an unreachable hand target, each with the reference's utime.

#include <chrono>
#include <condition_variable>
#include <mutex>

#include <catch2/catch.hpp>

#include "planner/feasibility_checker.h"
#include "planner/plan_problem.h"
#include "planner/planner.h"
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
  REQUIRE_FALSE(checker.Request({{"waist_upright", hand}}, 1));  // not a Position task
  REQUIRE_FALSE(checker.Request({{"no_such_task", hand}}, 1));
  REQUIRE_FALSE(checker.Request({}, 1));

  REQUIRE(checker.Request({{"left_wrist", hand + Eigen::Vector3d(0, 0, -0.05)}}, 10));
  const auto down = answers.WaitFor(10, 30.0);
  REQUIRE(down.has_value());
  CHECK(down->task == "left_wrist");
  CHECK(down->solved);
  CHECK(down->feasible);
  CHECK(down->max_residual <= 1e-3);

  REQUIRE(checker.Request({{"left_wrist", hand + Eigen::Vector3d(1.0, 0, 0)}}, 11));
  const auto ahead = answers.WaitFor(11, 30.0);
  REQUIRE(ahead.has_value());
  CHECK_FALSE(ahead->feasible);
  CHECK(ahead->max_residual > 0.1);  // the arm's reach falls far short
}

TEST_CASE("A squat's references are checked together, feasible only with each other, and a refused batch leaves the targets") {
  const std::string src = WBC_SOURCE_DIR;
  auto description = wbc::model::LoadRobotDescription(src + "/model/coman/coman.urdf", src + "/model/coman/coman.srdf");
  // The squat plan's answer gives the targets: its hands, and its waist
  // 0.98 of the way down (the check's least squares meets the plan's own
  // depth to 1.6 mm only: the edge of what is feasible).
  auto squat_robot = std::make_unique<wbc::model::RobotModel>(description, src + "/mjcf/coman_scene.xml");
  wbc::planner::PlanProblem squat(squat_robot.get(),
                                  wbc::planner::LoadPlanFile(src + "/controllers/config/coman_squat_plan.yaml", description));
  wbc::planner::Planner planner(&squat);
  const wbc::planner::PlanResult deepest = planner.Solve();
  REQUIRE(deepest.met);
  auto frame_at = [&](const Eigen::VectorXd& q, const char* frame) {
    squat_robot->Update(q, Eigen::VectorXd::Zero(squat_robot->nv()));
    return Eigen::Vector3d(squat_robot->FramePose(squat_robot->FrameIndex(frame)).translation());
  };
  const Eigen::Vector3d left = frame_at(deepest.q, "l_wrist"), right = frame_at(deepest.q, "r_wrist");
  const Eigen::Vector3d waist0 = frame_at(squat.start(), "Waist"), waist1 = frame_at(deepest.q, "Waist");

  Answers answers;
  FeasibilityChecker checker(
      std::make_unique<wbc::model::RobotModel>(description, src + "/mjcf/coman_scene.xml"),
      wbc::planner::LoadPlanFile(src + "/controllers/config/coman_squat_check_plan.yaml", description),
      [&](const wbc::plan_check_t& c) {
        std::lock_guard<std::mutex> lock(answers.mutex);
        answers.checks.push_back(c);
        answers.arrived.notify_all();
      },
      FeasibilityChecker::OnInfeasible::kRevertTargets);
  // The hands 0.18 m down without the waist: out of reach standing.
  REQUIRE(checker.Request({{"left_wrist", left}, {"right_wrist", right}}, 1));
  const auto hands = answers.WaitFor(1, 30.0);
  REQUIRE(hands.has_value());
  CHECK(hands->task == "left_wrist,right_wrist");
  CHECK_FALSE(hands->feasible);
  // Refused, so reverted: the hands are at home again, and the waist a
  // little lower with them there is feasible (with the hands kept 0.18 m
  // down it would not be).
  const Eigen::Vector3d waist_a_little = waist0 + Eigen::Vector3d(0, 0, -0.02);
  REQUIRE(checker.Request({{"waist_position", waist_a_little}}, 2));
  const auto little = answers.WaitFor(2, 30.0);
  REQUIRE(little.has_value());
  CHECK(little->feasible);
  // The squat's three targets together.
  const Eigen::Vector3d waist = waist0 + 0.98 * (waist1 - waist0);
  REQUIRE(checker.Request({{"left_wrist", left}, {"right_wrist", right}, {"waist_position", waist}}, 3));
  const auto together = answers.WaitFor(3, 30.0);
  REQUIRE(together.has_value());
  INFO("largest residual " << together->max_residual << " m, " << together->status);
  CHECK(together->feasible);
  // And 10 % deeper than the plan's depth: not.
  const Eigen::Vector3d deeper = waist0 + 1.1 * (waist1 - waist0);
  REQUIRE(checker.Request({{"waist_position", deeper}}, 4));
  const auto too_deep = answers.WaitFor(4, 30.0);
  REQUIRE(too_deep.has_value());
  CHECK_FALSE(too_deep->feasible);
  CHECK(too_deep->max_residual > wbc::planner::kMetResidual);
}
