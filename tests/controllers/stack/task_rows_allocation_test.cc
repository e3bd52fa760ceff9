// BuildTaskRows allocates nothing once the sizes are stable.

#include <random>

#include <catch2/catch.hpp>

#include "controllers/stack/task_rows.h"
#include "tests/controllers/stack/constant_items.h"
#include "tests/support/malloc_counter.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

using test::CountAllocations;

TEST_CASE("the allocation counter sees Eigen allocations") {
  const long n = CountAllocations([] {
    Eigen::VectorXd v(100);
    v.setOnes();
    REQUIRE(v.sum() == 100.0);
  });
  CHECK(n >= 1);
}

TEST_CASE("BuildTaskRows allocates nothing once sizes are stable") {
  auto robot = test::LoadComan(false);
  const int nv = robot->nv();
  std::mt19937 rng(1);
  robot->Update(test::RandomConfiguration(*robot, rng), test::RandomVector(nv, rng));
  TaskConfig config;
  config.name = "t";
  config.indices = {0, 2, 3, 5};
  config.disabled_joints = {robot->joint_names()[0], robot->joint_names()[10]};
  test::ConstantTask task(config, Eigen::MatrixXd::Random(6, nv), test::RandomVector(6, rng));
  TaskRows rows;
  std::vector<int> dofs;
  dofs.reserve(8);
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    ControlContext context;
    context.level = level;
    BuildTaskRows(task, *robot, context, rows);  // sizes the output
    const long n = CountAllocations([&] {
      for (int i = 0; i < 100; ++i) {
        BuildTaskRows(task, *robot, context, rows);
        MapJointsToDofs(task.config().disabled_joints, *robot, dofs);
        BuildTaskRows(task, dofs, robot->v(), context, rows);
      }
    });
    CHECK(n == 0);
    CHECK(rows.rows() == 4);
  }
}

}  // namespace
}  // namespace wbc::controllers
