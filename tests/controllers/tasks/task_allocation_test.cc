// Task updates allocate nothing once constructed: every tick's Update runs
// in a window that counts heap allocations (glibc's malloc family
// interposed; Eigen and operator new both use it).

#include <memory>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "controllers/tasks/cartesian_task.h"
#include "controllers/tasks/com_task.h"
#include "controllers/tasks/contact_task.h"
#include "controllers/tasks/minimum_velocity_task.h"
#include "controllers/tasks/postural_task.h"
#include "tests/support/coman.h"

#include "tests/support/malloc_counter.h"

namespace wbc::controllers {
namespace {

TaskConfig Named(std::string name) {
  TaskConfig config;
  config.name = std::move(name);
  return config;
}

TEST_CASE("the allocation counter sees Eigen allocations", "[tasks]") {
  const long n = test::CountAllocations([] {
    Eigen::VectorXd v(100);
    v.setOnes();
    REQUIRE(v.sum() == 100.0);
  });
  CHECK(n >= 1);
}

TEST_CASE("task updates allocate nothing", "[tasks]") {
  auto robot = test::LoadComan();
  std::vector<std::unique_ptr<Task>> tasks;
  tasks.push_back(std::make_unique<CartesianTask>(Named("w"), CartesianTask::Config{"l_wrist", "world"}, *robot));
  tasks.push_back(std::make_unique<CartesianTask>(Named("r"), CartesianTask::Config{"l_wrist", "r_sole"}, *robot));
  tasks.push_back(std::make_unique<ComTask>(Named("com"), *robot));
  tasks.push_back(std::make_unique<ContactTask>(Named("foot"), ContactTask::Config{"l_sole", true}, *robot));
  tasks.push_back(std::make_unique<PosturalTask>(Named("postural"), *robot));
  tasks.push_back(std::make_unique<MinimumVelocityTask>(Named("min"), *robot));
  std::mt19937 rng(41);
  for (int trial = 0; trial < 3; ++trial) {
    robot->Update(test::RandomConfiguration(*robot, rng), test::RandomVector(robot->nv(), rng));
    for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
      const ControlContext context{0.001, level};
      for (auto& task : tasks) {
        const long n = test::CountAllocations([&] { task->Update(*robot, context); });
        INFO(task->name() << " at level " << static_cast<int>(level));
        CHECK(n == 0);
      }
    }
  }
}

}  // namespace
}  // namespace wbc::controllers
