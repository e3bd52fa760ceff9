// Closed-loop kinematic IK with the Cartesian task converges: each tick
// x solves a least-squares problem with the feet held (contact tasks,
// heavily weighted) and the hand task, q <- Integrate(q, x, dT).

#include <random>

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include "controllers/stack/task_rows.h"
#include "controllers/tasks/cartesian_task.h"
#include "controllers/tasks/contact_task.h"
#include "tests/controllers/tasks/named_config.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

// One tick: every task's rows from BuildTaskRows (the stack's gain law),
// stacked with extra weights, solved with a tiny damping.
Eigen::VectorXd SolveTick(const std::vector<Task*>& tasks, const std::vector<double>& weights,
                          const model::RobotModel& robot, const ControlContext& context) {
  const int nv = robot.nv();
  Eigen::MatrixXd H = 1e-8 * Eigen::MatrixXd::Identity(nv, nv);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(nv);
  TaskRows rows;
  for (size_t t = 0; t < tasks.size(); ++t) {
    BuildTaskRows(*tasks[t], robot, context, rows);
    H += weights[t] * rows.A.transpose() * rows.A;
    g += weights[t] * rows.A.transpose() * rows.b;
  }
  return H.ldlt().solve(g);
}

void Converge(const std::string& base, const std::vector<int>& indices, double tolerance) {
  auto robot = test::LoadComan();
  const ControlContext context{0.001, ControlLevel::kVelocity};
  Eigen::VectorXd q = robot->Keyframe("home");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot->nv());
  robot->Update(q, zero);

  ContactTask left(Named("left_foot", 1.0), {"l_sole"}, *robot);
  ContactTask right(Named("right_foot", 1.0), {"r_sole"}, *robot);
  TaskConfig hand_config = Named("left_hand", 0.1);
  hand_config.indices = indices;
  CartesianTask hand(hand_config, {"l_wrist", base}, *robot);
  left.Update(*robot, context);
  right.Update(*robot, context);
  hand.Update(*robot, context);

  // Target: 5 cm forward, 3 cm right, 10 cm down (the squat's direction),
  // and a 0.2 rad turn about the base's z axis.
  Eigen::Isometry3d X_BT = hand.pose();
  X_BT.translation() += Eigen::Vector3d(0.05, -0.03, -0.10);
  X_BT.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X_BT.linear();
  hand.SetTarget(X_BT);
  const Eigen::Isometry3d X_W_lsole = robot->FramePose(robot->FrameIndex("l_sole"));

  const std::vector<Task*> tasks = {&left, &right, &hand};
  const std::vector<double> weights = {1e4, 1e4, 1.0};
  double first_error = -1.0, error = 0.0;
  for (int tick = 0; tick < 400; ++tick) {
    robot->Update(q, zero);
    for (Task* t : tasks) t->Update(*robot, context);
    error = 0.0;
    for (int i : indices) error = std::max(error, std::abs(hand.error()[i]));
    if (first_error < 0) first_error = error;
    const Eigen::VectorXd x = SolveTick(tasks, weights, *robot, context);
    robot->Integrate(q, x, context.dt_s, q);
  }
  INFO("base " << base << ": error " << first_error << " -> " << error);
  CHECK(first_error > 0.05);
  CHECK(error < tolerance);
  // The feet have not moved.
  robot->Update(q, zero);
  const Eigen::Isometry3d X = robot->FramePose(robot->FrameIndex("l_sole"));
  CHECK((X.translation() - X_W_lsole.translation()).norm() < 1e-4);
}

TEST_CASE("Cartesian position task in the world converges to 1e-4 m", "[tasks]") {
  Converge("world", {0, 1, 2}, 1e-4);
}

TEST_CASE("6-D Cartesian task relative to the waist converges", "[tasks]") {
  Converge("Waist", {0, 1, 2, 3, 4, 5}, 1e-4);
}

}  // namespace
}  // namespace wbc::controllers
