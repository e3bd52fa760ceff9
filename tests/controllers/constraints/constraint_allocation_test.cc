// Constraint updates, the wrench input and the torque prediction allocate
// nothing once constructed (glibc's malloc family interposed, as in
// tests/controllers/tasks/task_allocation_test.cc).

#include <memory>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "controllers/constraints/cartesian_velocity_limits.h"
#include "controllers/constraints/joint_position_limits.h"
#include "controllers/constraints/joint_velocity_limits.h"
#include "controllers/constraints/torque_limits.h"
#include "tests/support/coman.h"

#include "tests/support/malloc_counter.h"

namespace wbc::controllers {
namespace {

TEST_CASE("constraint updates allocate nothing", "[constraints]") {
  auto robot = test::LoadComan();
  TorqueLimits::Config torque_config;
  torque_config.sigma = 0.85;
  torque_config.alpha = 0.9;
  torque_config.contacts = {"l_leg_ft", "r_leg_ft"};
  torque_config.limits = {{"legs", 20.0}};
  auto torque = std::make_unique<TorqueLimits>("torque", torque_config, *robot);
  std::vector<std::unique_ptr<Constraint>> constraints;
  constraints.push_back(std::make_unique<JointPositionLimits>("jl", JointPositionLimits::Config{}, *robot));
  constraints.push_back(std::make_unique<JointVelocityLimits>("vl", JointVelocityLimits::Config{0.6}, *robot));
  constraints.push_back(std::make_unique<CartesianVelocityLimits>(
      "cv", CartesianVelocityLimits::Config{"l_wrist", 1.0, 1.0, {}}, *robot));
  std::mt19937 rng(42);
  Eigen::VectorXd tau(robot->num_joints());
  const Eigen::VectorXd x = test::RandomVector(robot->nv(), rng);
  const std::string left = "l_leg_ft";
  for (int trial = 0; trial < 3; ++trial) {
    robot->Update(test::RandomConfiguration(*robot, rng), test::RandomVector(robot->nv(), rng));
    for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
      const ControlContext context{0.001, level};
      for (auto& c : constraints) {
        const long n = test::CountAllocations([&] { c->Update(*robot, context); });
        INFO(c->name());
        CHECK(n == 0);
      }
      const long n = test::CountAllocations([&] {
        torque->SetMeasuredWrench(left, Eigen::Vector3d(1, 2, 150), Eigen::Vector3d(0.1, 0.2, 0.3));
        torque->SetMeasuredWrench(1, Eigen::Vector3d(1, 2, 150), Eigen::Vector3d(0.1, 0.2, 0.3));
        torque->Update(*robot, context);
        torque->PredictedTorques(x, tau);
      });
      CHECK(n == 0);
    }
  }
}

}  // namespace
}  // namespace wbc::controllers
