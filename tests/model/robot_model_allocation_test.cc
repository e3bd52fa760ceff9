// RobotModel allocates nothing per call after construction.

#include "model/robot_model.h"

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "tests/support/coman.h"
#include "tests/support/malloc_counter.h"

namespace wbc::model {
namespace {

TEST_CASE("Update and every query allocate nothing", "[model]") {
  auto robot = test::LoadComan(false);
  std::mt19937 rng(11);
  const Eigen::VectorXd q = test::RandomConfiguration(*robot, rng);
  const Eigen::VectorXd v = test::RandomVector(robot->nv(), rng);
  Eigen::MatrixXd J(6, robot->nv()), Jc(3, robot->nv());
  Eigen::VectorXd q_out(robot->nq()), v_out(robot->nv());
  const int frame = robot->FrameIndex("l_wrist");
  double sink = 0.0;
  const long allocations = test::CountAllocations([&] {
    for (int i = 0; i < 100; ++i) {
      robot->Update(q, v);
      robot->FrameJacobian(frame, J);
      robot->CenterOfMassJacobian(Jc);
      sink += robot->FramePose(frame).translation().x() + robot->FrameBiasAcceleration(frame)[0] +
              robot->CenterOfMass().z() + robot->CenterOfMassBiasAcceleration().z() +
              robot->mass_matrix()(0, 0) + robot->bias()[0] + robot->gravity()[2];
      robot->Integrate(q, v, 0.001, q_out);
      robot->Difference(q, q_out, 0.001, v_out);
    }
  });
  CHECK(std::isfinite(sink));
  CHECK(allocations == 0);
}

}  // namespace
}  // namespace wbc::model
