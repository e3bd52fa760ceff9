// Every task's Jacobian and Jdot v against finite differences along the
// configuration manifold: q(t +- h) = Integrate(q, +-v, h), with v held
// constant (qdd = 0), so that d/dt (J v) = Jdot v.

#include <functional>
#include <memory>
#include <random>

#include <catch2/catch.hpp>

#include "controllers/tasks/cartesian_task.h"
#include "controllers/tasks/com_task.h"
#include "controllers/tasks/contact_task.h"
#include "controllers/tasks/minimum_velocity_task.h"
#include "controllers/tasks/pose_error.h"
#include "controllers/tasks/postural_task.h"
#include "tests/controllers/tasks/named_config.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

using model::RobotModel;
using model::Vector6d;

const ControlContext kVelocity{0.001, ControlLevel::kVelocity};
const ControlContext kAcceleration{0.001, ControlLevel::kAcceleration};

// The task's "output" at the robot's current state, as a 6-D (or 3-D, n-D)
// quantity whose time derivative is J v: positions directly, orientations
// through the log map of the relative rotation.
struct Output {
  Eigen::VectorXd linear;     // differentiated directly
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // differentiated by log(R+ R-^T)
  bool has_rotation = false;
};

// Central difference of the output along v: (y(q+) - y(q-)) / 2h.
Eigen::VectorXd OutputRate(RobotModel& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                           double h, const std::function<Output()>& output) {
  Eigen::VectorXd qp(robot.nq()), qm(robot.nq());
  robot.Integrate(q, v, h, qp);
  robot.Integrate(q, v, -h, qm);
  robot.Update(qp, v);
  const Output yp = output();
  robot.Update(qm, v);
  const Output ym = output();
  const int n = static_cast<int>(yp.linear.size());
  Eigen::VectorXd rate(n + (yp.has_rotation ? 3 : 0));
  rate.head(n) = (yp.linear - ym.linear) / (2 * h);
  if (yp.has_rotation) rate.tail<3>() = RotationLog(yp.R * ym.R.transpose()) / (2 * h);
  return rate;
}

// J v against the output's rate, for every unit direction (one column at a
// time) and a random direction; then Jdot v against (J(q+) v - J(q-) v)/2h.
void CheckTask(RobotModel& robot, Task& task, const std::function<Output()>& output,
               std::mt19937& rng, int trials = 5) {
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::VectorXd q = test::RandomConfiguration(robot, rng, 0.1);
    const Eigen::VectorXd v = test::RandomVector(robot.nv(), rng, 1.0);
    robot.Update(q, v);
    task.Update(robot, kAcceleration);
    const Eigen::MatrixXd J = task.jacobian();
    const Eigen::VectorXd Jdot_v = task.bias_acceleration();
    REQUIRE(J.rows() == task.dim());
    REQUIRE(J.cols() == robot.nv());

    // Jacobian, column by column.
    const double h = 1e-6;
    Eigen::MatrixXd J_fd(J.rows(), J.cols());
    for (int i = 0; i < robot.nv(); ++i) {
      const Eigen::VectorXd e_i = Eigen::VectorXd::Unit(robot.nv(), i);
      J_fd.col(i) = OutputRate(robot, q, e_i, h, output);
    }
    INFO("task " << task.name() << ", trial " << trial);
    CHECK((J - J_fd).cwiseAbs().maxCoeff() < 1e-6);

    // Jdot v.
    const double hv = 1e-5;
    Eigen::VectorXd qp(robot.nq()), qm(robot.nq());
    robot.Integrate(q, v, hv, qp);
    robot.Integrate(q, v, -hv, qm);
    robot.Update(qp, v);
    task.Update(robot, kAcceleration);
    const Eigen::VectorXd Jv_p = task.jacobian() * v;
    robot.Update(qm, v);
    task.Update(robot, kAcceleration);
    const Eigen::VectorXd Jv_m = task.jacobian() * v;
    const Eigen::VectorXd Jdot_v_fd = (Jv_p - Jv_m) / (2 * hv);
    const double scale = std::max(1.0, Jdot_v_fd.cwiseAbs().maxCoeff());
    CHECK((Jdot_v - Jdot_v_fd).cwiseAbs().maxCoeff() < 1e-5 * scale);

    // At velocity level the bias is not computed (and must be zero).
    robot.Update(q, v);
    task.Update(robot, kVelocity);
    CHECK(task.bias_acceleration().isZero(0.0));
    CHECK((task.jacobian() - J).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("Cartesian task in the world: J and Jdot v match finite differences", "[tasks]") {
  auto robot = test::LoadComan();
  std::mt19937 rng(11);
  for (const std::string frame : {"l_wrist", "r_sole", "Waist"}) {
    CartesianTask task(Named(frame + "_task"), {frame, "world"}, *robot);
    const int f = robot->FrameIndex(frame);
    CheckTask(*robot, task, [&] {
      const Eigen::Isometry3d X = robot->FramePose(f);
      return Output{X.translation(), X.linear(), true};
    }, rng);
  }
}

TEST_CASE("Cartesian task relative to a moving frame: J and Jdot v match finite differences",
          "[tasks]") {
  auto robot = test::LoadComan();
  std::mt19937 rng(12);
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"l_wrist", "Waist"}, {"r_wrist", "l_sole"}, {"l_sole", "r_wrist"}};
  for (const auto& [distal, base] : pairs) {
    CartesianTask task(Named(distal + "_in_" + base), {distal, base}, *robot);
    const int d = robot->FrameIndex(distal);
    const int b = robot->FrameIndex(base);
    CheckTask(*robot, task, [&] {
      const Eigen::Isometry3d X_BD = robot->FramePose(b).inverse() * robot->FramePose(d);
      return Output{X_BD.translation(), X_BD.linear(), true};
    }, rng);
    // The pose the task reports is X_BD.
    CHECK((task.pose().matrix() -
           (robot->FramePose(b).inverse() * robot->FramePose(d)).matrix()).cwiseAbs().maxCoeff() <
          1e-12);
  }
}

TEST_CASE("CoM task: J and Jdot v match finite differences", "[tasks]") {
  auto robot = test::LoadComan();
  std::mt19937 rng(13);
  ComTask task(Named("com"), *robot);
  CheckTask(*robot, task, [&] { return Output{robot->CenterOfMass()}; }, rng);
}

TEST_CASE("contact task: J and Jdot v match finite differences", "[tasks]") {
  auto robot = test::LoadComan();
  std::mt19937 rng(14);
  ContactTask task(Named("left_foot"), {"l_sole"}, *robot);
  const int f = robot->FrameIndex("l_sole");
  CheckTask(*robot, task, [&] {
    const Eigen::Isometry3d X = robot->FramePose(f);
    return Output{X.translation(), X.linear(), true};
  }, rng);
}

TEST_CASE("postural task: J selects the joint columns and e = q_T - q", "[tasks]") {
  auto robot = test::LoadComan();
  std::mt19937 rng(15);
  PosturalTask task(Named("postural"), *robot);
  CheckTask(*robot, task, [&] {
    Eigen::VectorXd qj(robot->num_joints());
    for (int j = 0; j < robot->num_joints(); ++j) qj[j] = robot->q()[robot->qpos_address(j)];
    return Output{qj};
  }, rng);
  // The floating-base columns are zero.
  CHECK(task.jacobian().leftCols(6).isZero(0.0));
  const Eigen::VectorXd target = test::RandomVector(robot->num_joints(), rng, 0.5);
  task.SetTarget(target);
  const Eigen::VectorXd q = test::RandomConfiguration(*robot, rng);
  robot->Update(q, Eigen::VectorXd::Zero(robot->nv()));
  task.Update(*robot, kVelocity);
  for (int j = 0; j < robot->num_joints(); ++j) {
    CHECK(task.error()[j] == Approx(target[j] - q[robot->qpos_address(j)]).margin(1e-15));
  }
  task.SetJointTarget(*robot, "LKneeSag", 1.0);
  CHECK(task.target()[robot->description().JointIndex("LKneeSag")] == 1.0);
  CHECK_THROWS_AS(task.SetJointTarget(*robot, "LKnee", 1.0), std::invalid_argument);
  CHECK_THROWS_AS(task.SetTarget(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST_CASE("minimum velocity task is the identity with zero error", "[tasks]") {
  auto robot = test::LoadComan();
  MinimumVelocityTask task(Named("min_vel"), *robot);
  robot->Update(robot->Keyframe("home"), Eigen::VectorXd::Ones(robot->nv()));
  task.Update(*robot, kAcceleration);
  CHECK(task.dim() == robot->nv());
  CHECK(task.jacobian().isIdentity(0.0));
  CHECK(task.error().isZero(0.0));
  CHECK(task.bias_acceleration().isZero(0.0));
}

TEST_CASE("Cartesian error is the log map towards the target, in the base axes", "[tasks]") {
  auto robot = test::LoadComan();
  std::mt19937 rng(16);
  CartesianTask task(Named("lw"), {"l_wrist", "Waist"}, *robot);
  robot->Update(test::RandomConfiguration(*robot, rng), Eigen::VectorXd::Zero(robot->nv()));
  task.Update(*robot, kVelocity);
  // The first Update captures the current pose: zero error.
  CHECK(task.error().cwiseAbs().maxCoeff() < 1e-12);
  // A target rotated by a known rotation vector about the base axes and
  // shifted by a known offset gives exactly that error.
  const Eigen::Vector3d dp(0.01, -0.02, 0.03), w(0.3, -0.2, 0.1);
  Eigen::Isometry3d X_BT = task.pose();
  X_BT.translation() += dp;
  X_BT.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * X_BT.linear();
  Vector6d twist;
  twist << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  task.SetTarget(X_BT, twist);
  task.Update(*robot, kVelocity);
  CHECK((task.error().head<3>() - dp).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((task.error().tail<3>() - w).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((task.feedforward() - twist).cwiseAbs().maxCoeff() == 0.0);
  CHECK_THROWS_WITH(CartesianTask(Named("bad"), {"l_hand", "world"}, *robot),
                    Catch::Contains("l_hand") && Catch::Contains("l_wrist"));
  CHECK_THROWS_AS(CartesianTask(Named("bad"), {"l_wrist", "l_wrist"}, *robot), std::invalid_argument);
}

}  // namespace
}  // namespace wbc::controllers
