// StaticTorque against MuJoCo's inverse dynamics at rest and against finite
// differences of itself on the configuration manifold.

#include "model/static_torque.h"

#include <functional>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "tests/support/coman.h"

namespace wbc::model {
namespace {

using test::LoadComan;
using test::RandomConfiguration;
using test::RandomVector;

const std::vector<std::string> kWrenchFrames = {"l_leg_ft", "r_leg_ft", "l_arm_ft"};

std::vector<int> FrameIndices(const RobotModel& robot) {
  std::vector<int> frames;
  for (const auto& f : kWrenchFrames) frames.push_back(robot.FrameIndex(f));
  return frames;
}

std::vector<Vector6d> RandomWrenches(std::mt19937& rng) {
  std::vector<Vector6d> w;
  for (std::size_t c = 0; c < kWrenchFrames.size(); ++c) w.push_back(RandomVector(6, rng, 100.0));
  return w;
}

// (qfrc_inverse - sum J^T w) on the actuated dofs, MuJoCo at qvel = qacc = 0.
Eigen::VectorXd InverseDynamicsAtRest(const RobotModel& robot, const Eigen::VectorXd& q,
                                      const std::vector<Vector6d>& w_W) {
  mjModel* m = mj_copyModel(nullptr, robot.mj_model());
  m->opt.disableflags |= mjDSBL_CONSTRAINT;
  mjData* d = mj_makeData(m);
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = q;
  mj_inverse(m, d);
  Eigen::VectorXd qfrc = Eigen::Map<Eigen::VectorXd>(d->qfrc_inverse, m->nv);
  Eigen::VectorXd ext = Eigen::VectorXd::Zero(m->nv);
  Eigen::MatrixXd J(6, m->nv);
  for (std::size_t c = 0; c < kWrenchFrames.size(); ++c) {
    robot.FrameJacobian(robot.FrameIndex(kWrenchFrames[c]), J);
    ext += J.transpose() * w_W[c];
  }
  Eigen::VectorXd tau(robot.num_joints());
  for (int j = 0; j < robot.num_joints(); ++j) {
    const int i = robot.dof_address(j);
    tau[j] = qfrc[i] - ext[i];
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return tau;
}

// G (num_joints x nv) against central differences of tau_at, the static
// torque at a configuration, along each dof's tangent direction at q.
void CheckAgainstCentralDifferences(RobotModel& robot, const Eigen::VectorXd& q,
                                    const Eigen::MatrixXd& G,
                                    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& tau_at) {
  const double eps = 1e-6;
  const double scale = 1.0 + G.cwiseAbs().maxCoeff();
  Eigen::VectorXd q_p(robot.nq()), q_m(robot.nq());
  for (int j = 0; j < robot.nv(); ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(robot.nv(), j);
    robot.Integrate(q, e, eps, q_p);
    robot.Integrate(q, e, -eps, q_m);
    const Eigen::VectorXd fd = (tau_at(q_p) - tau_at(q_m)) / (2 * eps);
    INFO("dof " << j);
    CHECK((G.col(j) - fd).cwiseAbs().maxCoeff() < 1e-5 * scale);
  }
}

TEST_CASE("static torques equal MuJoCo's inverse dynamics at rest minus the wrench term",
          "[model][static]") {
  auto robot = LoadComan();
  StaticTorque statics(*robot, FrameIndices(*robot));
  std::mt19937 rng(11);
  const int n = robot->num_joints();
  Eigen::VectorXd tau(n);
  Eigen::MatrixXd G(n, robot->nv());
  const std::vector<bool> no_rows(n, false);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(*robot, rng);
    robot->Update(q, Eigen::VectorXd::Zero(robot->nv()));
    const auto w = RandomWrenches(rng);
    statics.Compute(*robot, w, no_rows, tau, G);
    const Eigen::VectorXd expected = InverseDynamicsAtRest(*robot, q, w);
    CHECK((tau - expected).cwiseAbs().maxCoeff() < 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("the static torques' posture Jacobian matches finite differences on the manifold",
          "[model][static]") {
  auto robot = LoadComan();
  StaticTorque statics(*robot, FrameIndices(*robot));
  std::mt19937 rng(12);
  const int n = robot->num_joints();
  const int nv = robot->nv();
  const std::vector<bool> all_rows(n, true), no_rows(n, false);
  Eigen::VectorXd tau(n);
  Eigen::MatrixXd G(n, nv), unused(n, nv);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(*robot, rng);
    const auto w = RandomWrenches(rng);  // held fixed in the world
    robot->Update(q, Eigen::VectorXd::Zero(nv));
    G.setConstant(std::nan(""));
    statics.Compute(*robot, w, all_rows, tau, G);
    REQUIRE(G.allFinite());
    INFO("trial " << trial);
    CheckAgainstCentralDifferences(*robot, q, G, [&](const Eigen::VectorXd& q2) {
      Eigen::VectorXd tau2(n);
      robot->Update(q2, Eigen::VectorXd::Zero(nv));
      statics.Compute(*robot, w, no_rows, tau2, unused);
      return tau2;
    });
  }
}

TEST_CASE("with the centre of pressure following the CoM, the Jacobian moves each wrench's line "
          "of action with the CoM's horizontal displacement",
          "[model][static]") {
  auto robot = LoadComan();
  StaticTorque follows(*robot, FrameIndices(*robot), true);
  StaticTorque fixed(*robot, FrameIndices(*robot), false);
  std::mt19937 rng(15);
  const int n = robot->num_joints();
  const int nv = robot->nv();
  const std::vector<bool> all_rows(n, true), no_rows(n, false);
  Eigen::VectorXd tau(n);
  Eigen::MatrixXd G(n, nv), unused(n, nv);
  const Eigen::Vector3d vertical(0, 0, 1);
  const Eigen::VectorXd q = RandomConfiguration(*robot, rng);
  const auto w = RandomWrenches(rng);
  robot->Update(q, Eigen::VectorXd::Zero(nv));
  const Eigen::Vector3d com = robot->CenterOfMass();
  follows.Compute(*robot, w, all_rows, tau, G);
  // At q2, the wrenches with their lines of action moved by the CoM's
  // horizontal displacement, through the fixed-wrench model.
  CheckAgainstCentralDifferences(*robot, q, G, [&](const Eigen::VectorXd& q2) {
    robot->Update(q2, Eigen::VectorXd::Zero(nv));
    Eigen::Vector3d d = robot->CenterOfMass() - com;
    d -= vertical * vertical.dot(d);
    std::vector<Vector6d> moved = w;
    for (auto& wc : moved) wc.tail<3>() += d.cross(Eigen::Vector3d(wc.head<3>()));
    Eigen::VectorXd tau2(n);
    fixed.Compute(*robot, moved, no_rows, tau2, unused);
    return tau2;
  });
}

TEST_CASE("rows not asked for are left untouched", "[model][static]") {
  auto robot = LoadComan();
  StaticTorque statics(*robot, FrameIndices(*robot));
  std::mt19937 rng(13);
  const int n = robot->num_joints();
  robot->Update(RandomConfiguration(*robot, rng), Eigen::VectorXd::Zero(robot->nv()));
  std::vector<bool> rows(n, false);
  rows[3] = true;
  Eigen::VectorXd tau(n);
  Eigen::MatrixXd G = Eigen::MatrixXd::Constant(n, robot->nv(), 7.0);
  statics.Compute(*robot, RandomWrenches(rng), rows, tau, G);
  CHECK(G.row(2).isConstant(7.0));
  CHECK_FALSE(G.row(3).isConstant(7.0));
}

TEST_CASE("balanced wrenches hold the floating base against gravity and change no balanced one",
          "[model][static]") {
  auto robot = LoadComan();
  const std::vector<int> feet = {robot->FrameIndex("l_leg_ft"), robot->FrameIndex("r_leg_ft")};
  StaticTorque statics(*robot, feet);
  std::mt19937 rng(14);
  Eigen::MatrixXd J(6, robot->nv());
  for (int trial = 0; trial < 10; ++trial) {
    robot->Update(RandomConfiguration(*robot, rng), Eigen::VectorXd::Zero(robot->nv()));
    std::vector<Vector6d> w = {RandomVector(6, rng, 100.0), RandomVector(6, rng, 100.0)};
    statics.Balance(*robot, 0.05, w);
    Eigen::VectorXd base = Eigen::VectorXd::Zero(6);
    for (std::size_t c = 0; c < feet.size(); ++c) {
      robot->FrameJacobian(feet[c], J);
      base += J.leftCols<6>().transpose() * w[c];
    }
    const Eigen::VectorXd g = robot->gravity().head<6>();
    CHECK((base - g).cwiseAbs().maxCoeff() < 1e-9 * (1 + g.cwiseAbs().maxCoeff()));
    std::vector<Vector6d> again = w;
    statics.Balance(*robot, 0.05, again);
    for (std::size_t c = 0; c < feet.size(); ++c) CHECK((again[c] - w[c]).cwiseAbs().maxCoeff() < 1e-9);
  }
}

}  // namespace
}  // namespace wbc::model
