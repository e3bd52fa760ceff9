// ContactWrenches: the filter of the paper's eq. (9), read as a low-pass,
// and the wrenches' generalised force.

#include "controllers/constraints/contact_wrenches.h"

#include <random>

#include <catch2/catch.hpp>

#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

using model::Vector6d;

TEST_CASE("the wrench filter is the exponential moving average of eq. (9)", "[constraints][torque]") {
  auto robot = test::LoadComan();
  ContactWrenches wrenches(*robot, {"l_leg_ft", "r_leg_ft"}, 0.9);
  std::mt19937 rng(22);
  Vector6d expected = Vector6d::Zero();
  for (int k = 0; k < 20; ++k) {
    const Vector6d w = Vector6d(test::RandomVector(6, rng, 100.0));
    wrenches.SetMeasured(1, w.head<3>(), w.tail<3>());
    expected = k == 0 ? w : Vector6d(expected + 0.9 * (w - expected));
    CHECK((wrenches.filtered(1) - expected).cwiseAbs().maxCoeff() < 1e-12);
  }
  // A step is approached monotonically, never overshot (unlike the literal
  // reading of the printed eq. 9).
  wrenches.Reset();
  wrenches.SetMeasured(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  double previous = 0.0;
  for (int k = 0; k < 10; ++k) {
    wrenches.SetMeasured(0, Eigen::Vector3d(0, 0, 100), Eigen::Vector3d::Zero());
    const double fz = wrenches.filtered(0)[2];
    CHECK(fz > previous);
    CHECK(fz <= 100.0);
    previous = fz;
  }
  CHECK(previous == Approx(100.0).epsilon(1e-8));
  CHECK(wrenches.Index("r_leg_ft") == 1);
  CHECK(wrenches.Index("l_sole") == -1);
  CHECK_THROWS_AS(ContactWrenches(*robot, {"l_leg_ft"}, 0.0), std::invalid_argument);
  CHECK_THROWS_WITH(ContactWrenches(*robot, {"l_foot_ft"}, 1.0), Catch::Contains("l_leg_ft"));
}

TEST_CASE("the wrenches' generalised force is sum J^T w in world axes", "[constraints][torque]") {
  auto robot = test::LoadComan();
  ContactWrenches wrenches(*robot, {"l_leg_ft", "r_leg_ft"}, 1.0);
  std::mt19937 rng(26);
  robot->Update(test::RandomConfiguration(*robot, rng), Eigen::VectorXd::Zero(robot->nv()));
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(robot->nv());
  Eigen::MatrixXd J(6, robot->nv());
  for (int c = 0; c < 2; ++c) {
    const Vector6d w_S = Vector6d(test::RandomVector(6, rng, 50.0));
    wrenches.SetMeasured(c, w_S.head<3>(), w_S.tail<3>());
    const int frame = robot->FrameIndex(c == 0 ? "l_leg_ft" : "r_leg_ft");
    const Eigen::Matrix3d R = robot->FramePose(frame).linear();
    Vector6d w_W;
    w_W << R * w_S.head<3>(), R * w_S.tail<3>();
    robot->FrameJacobian(frame, J);
    expected += J.transpose() * w_W;
  }
  wrenches.Update(*robot);
  CHECK((wrenches.generalized_force() - expected).cwiseAbs().maxCoeff() < 1e-9);
}

}  // namespace
}  // namespace wbc::controllers
