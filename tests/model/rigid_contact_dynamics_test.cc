// RigidContactDynamics: the held frames do not accelerate, and the extra
// force is a contact wrench (in the range of J^T); without frames, M^-1 f.

#include "model/rigid_contact_dynamics.h"

#include <random>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "tests/support/coman.h"

namespace wbc::model {
namespace {

using test::LoadComan;
using test::RandomConfiguration;
using test::RandomVector;

TEST_CASE("without frames the acceleration is M^-1 f", "[model][dynamics]") {
  auto robot = LoadComan();
  RigidContactDynamics dynamics(*robot, {});
  std::mt19937 rng(21);
  Eigen::VectorXd qdd(robot->nv());
  for (int trial = 0; trial < 10; ++trial) {
    robot->Update(RandomConfiguration(*robot, rng), RandomVector(robot->nv(), rng));
    const Eigen::VectorXd f = RandomVector(robot->nv(), rng, 20.0);
    REQUIRE(dynamics.Prepare(*robot));
    dynamics.Acceleration(*robot, f, qdd);
    const Eigen::VectorXd expected = robot->mass_matrix().llt().solve(f);
    CHECK((qdd - expected).cwiseAbs().maxCoeff() < 1e-9 * (1 + expected.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("held frames do not accelerate and the contact force lies in the range of J^T",
          "[model][dynamics]") {
  auto robot = LoadComan();
  const int lf = robot->FrameIndex("l_sole"), rf = robot->FrameIndex("r_sole");
  RigidContactDynamics dynamics(*robot, {lf, rf});
  std::mt19937 rng(22);
  const int nv = robot->nv();
  Eigen::VectorXd qdd(nv);
  Eigen::MatrixXd J(12, nv), Jf(6, nv);
  for (int trial = 0; trial < 10; ++trial) {
    robot->Update(RandomConfiguration(*robot, rng), RandomVector(nv, rng));
    const Eigen::VectorXd f = RandomVector(nv, rng, 20.0);
    REQUIRE(dynamics.Prepare(*robot));
    dynamics.Acceleration(*robot, f, qdd);
    robot->FrameJacobian(lf, Jf);
    J.topRows(6) = Jf;
    robot->FrameJacobian(rf, Jf);
    J.bottomRows(6) = Jf;
    Eigen::VectorXd acc(12);
    acc << robot->FrameBiasAcceleration(lf), robot->FrameBiasAcceleration(rf);
    acc += J * qdd;
    CHECK(acc.cwiseAbs().maxCoeff() < 1e-8 * (1 + qdd.cwiseAbs().maxCoeff()));
    const Eigen::VectorXd contact = robot->mass_matrix() * qdd - f;
    const Eigen::VectorXd lambda = J.transpose().colPivHouseholderQr().solve(contact);
    CHECK((J.transpose() * lambda - contact).cwiseAbs().maxCoeff() <
          1e-8 * (1 + contact.cwiseAbs().maxCoeff()));
  }
}

}  // namespace
}  // namespace wbc::model
