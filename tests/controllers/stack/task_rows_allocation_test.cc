// BuildTaskRows allocates nothing once the sizes are stable. Counts every
// heap allocation (malloc, which Eigen and operator new both use) in a window
// around the calls, by interposing glibc's malloc family.

#include <atomic>
#include <cstdlib>
#include <random>

#include <catch2/catch.hpp>

#include "controllers/stack/task_rows.h"
#include "tests/controllers/stack/constant_items.h"
#include "tests/support/coman.h"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void Count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  Count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  Count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  Count();
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}

namespace wbc::controllers {
namespace {

// Allocations made by f().
template <typename F>
long CountAllocations(F&& f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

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
