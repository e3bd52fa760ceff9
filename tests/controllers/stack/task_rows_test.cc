// BuildTaskRows: gains, row selection, weight and joint mask, in one place.

#include "controllers/stack/task_rows.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "tests/controllers/stack/constant_items.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

using test::ConstantTask;

constexpr int kNv = 35;

ConstantTask MakeTask(std::mt19937& rng, int dim, TaskConfig config) {
  ConstantTask task(std::move(config), Eigen::MatrixXd::Random(dim, kNv), test::RandomVector(dim, rng));
  task.mutable_feedforward() = test::RandomVector(dim, rng);
  task.mutable_feedforward_acceleration() = test::RandomVector(dim, rng);
  task.mutable_bias_acceleration() = test::RandomVector(dim, rng);
  return task;
}

TEST_CASE("velocity rows are J and xdot_ff + lambda/dT e, weighted by sqrt(w)") {
  std::mt19937 rng(1);
  TaskConfig config;
  config.name = "t";
  config.lambda = 0.3;
  config.weight = 4.0;
  ConstantTask task = MakeTask(rng, 6, config);
  ControlContext context;
  context.dt_s = 0.01;
  TaskRows rows;
  BuildTaskRows(task, {}, Eigen::VectorXd::Zero(kNv), context, rows);
  REQUIRE(rows.rows() == 6);
  REQUIRE(rows.A.cols() == kNv);
  CHECK((rows.A - 2.0 * task.jacobian()).norm() < 1e-12);
  const Eigen::VectorXd target = task.feedforward() + (0.3 / 0.01) * task.error();
  CHECK((rows.b - 2.0 * target).norm() < 1e-12);
  CHECK(rows.weight == 4.0);

  // The residual is the weighted one.
  const Eigen::VectorXd x = test::RandomVector(kNv, rng);
  const double expected = 4.0 * (task.jacobian() * x - target).squaredNorm();
  CHECK(rows.Residual(x) == Approx(expected).epsilon(1e-12));
}

TEST_CASE("acceleration rows are J and a_ff + kd (xdot_ff - J v) + kp e - Jdot v") {
  std::mt19937 rng(2);
  TaskConfig config;
  config.name = "t";
  config.kp = 50.0;
  config.kd = 7.0;
  config.weight = 0.25;
  ConstantTask task = MakeTask(rng, 5, config);
  const Eigen::VectorXd v = test::RandomVector(kNv, rng);
  ControlContext context;
  context.level = ControlLevel::kAcceleration;
  TaskRows rows;
  BuildTaskRows(task, {}, v, context, rows);
  const Eigen::VectorXd target = task.feedforward_acceleration() +
                                 7.0 * (task.feedforward() - task.jacobian() * v) +
                                 50.0 * task.error() - task.bias_acceleration();
  CHECK((rows.A - 0.5 * task.jacobian()).norm() < 1e-12);
  CHECK((rows.b - 0.5 * target).norm() < 1e-12);
}

TEST_CASE("indices select rows in order and bad indices throw") {
  std::mt19937 rng(3);
  TaskConfig config;
  config.name = "sel";
  config.indices = {1, 3, 4};
  ConstantTask task = MakeTask(rng, 6, config);
  ControlContext context;
  TaskRows rows;
  BuildTaskRows(task, {}, Eigen::VectorXd::Zero(kNv), context, rows);
  REQUIRE(rows.rows() == 3);
  const Eigen::VectorXd target = task.feedforward() + (1.0 / context.dt_s) * task.error();
  for (int r = 0; r < 3; ++r) {
    const int i = config.indices[r];
    CHECK((rows.A.row(r) - task.jacobian().row(i)).norm() < 1e-12);
    CHECK(rows.b(r) == Approx(target(i)).epsilon(1e-12));
  }
  task.mutable_config().indices = {2, 6};
  CHECK_THROWS_AS(BuildTaskRows(task, {}, Eigen::VectorXd::Zero(kNv), context, rows),
                  std::invalid_argument);
  task.mutable_config().indices = {3, 2};
  CHECK_THROWS_AS(BuildTaskRows(task, {}, Eigen::VectorXd::Zero(kNv), context, rows),
                  std::invalid_argument);
}

TEST_CASE("an inactive task gives no rows") {
  std::mt19937 rng(4);
  TaskConfig config;
  config.name = "off";
  config.active = false;
  ConstantTask task = MakeTask(rng, 6, config);
  TaskRows rows;
  BuildTaskRows(task, {}, Eigen::VectorXd::Zero(kNv), ControlContext(), rows);
  CHECK(rows.rows() == 0);
  CHECK(rows.Residual(Eigen::VectorXd::Ones(kNv)) == 0.0);
}

TEST_CASE("disabled dofs zero exactly their columns") {
  std::mt19937 rng(5);
  TaskConfig config;
  config.name = "mask";
  ConstantTask task = MakeTask(rng, 6, config);
  TaskRows rows;
  const std::vector<int> dofs = {7, 20};
  BuildTaskRows(task, dofs, Eigen::VectorXd::Zero(kNv), ControlContext(), rows);
  for (int c = 0; c < kNv; ++c) {
    if (c == 7 || c == 20) {
      CHECK(rows.A.col(c).norm() == 0.0);
    } else {
      CHECK((rows.A.col(c) - task.jacobian().col(c)).norm() < 1e-12);
    }
  }
  CHECK_THROWS_AS(BuildTaskRows(task, {kNv}, Eigen::VectorXd::Zero(kNv), ControlContext(), rows),
                  std::invalid_argument);
}

TEST_CASE("disabled_joints are mapped through the robot's joint names") {
  auto robot = test::LoadComan(false);
  REQUIRE(robot->nv() == kNv);
  std::mt19937 rng(6);
  Eigen::VectorXd q = test::RandomConfiguration(*robot, rng);
  robot->Update(q, test::RandomVector(kNv, rng));
  TaskConfig config;
  config.name = "mask";
  config.disabled_joints = {robot->joint_names()[3], robot->joint_names()[17]};
  ConstantTask task = MakeTask(rng, 6, config);
  ControlContext context;
  context.level = ControlLevel::kAcceleration;
  TaskRows rows;
  BuildTaskRows(task, *robot, context, rows);

  std::vector<int> dofs;
  MapJointsToDofs(config.disabled_joints, *robot, dofs);
  REQUIRE(dofs.size() == 2);
  CHECK(dofs[0] == robot->dof_address(3));
  CHECK(dofs[1] == robot->dof_address(17));
  TaskRows expected;
  BuildTaskRows(task, dofs, robot->v(), context, expected);
  CHECK((rows.A - expected.A).norm() == 0.0);
  CHECK((rows.b - expected.b).norm() == 0.0);
  CHECK(rows.A.col(dofs[0]).norm() == 0.0);
  CHECK(rows.A.col(dofs[1]).norm() == 0.0);
  CHECK(rows.A.col(dofs[0] + 1).norm() > 0.0);

  task.mutable_config().disabled_joints = {"no_such_joint"};
  CHECK_THROWS_AS(BuildTaskRows(task, *robot, context, rows), std::invalid_argument);
}

}  // namespace
}  // namespace wbc::controllers
