// Joint position, joint velocity and Cartesian velocity limits.

#include <random>

#include <catch2/catch.hpp>

#include "controllers/constraints/cartesian_velocity_limits.h"
#include "controllers/constraints/joint_position_limits.h"
#include "controllers/constraints/joint_velocity_limits.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

const ControlContext kVelocity{0.001, ControlLevel::kVelocity};
const ControlContext kAcceleration{0.001, ControlLevel::kAcceleration};

TEST_CASE("joint position bounds keep one step inside and never cross", "[constraints]") {
  auto robot = test::LoadComan();
  JointPositionLimits limits("joint_limits", {0.5, 0.1}, *robot);
  std::mt19937 rng(31);
  for (int trial = 0; trial < 100; ++trial) {
    // Margin -0.3: some joints start up to 0.3 rad outside their range.
    const Eigen::VectorXd q = test::RandomConfiguration(*robot, rng, trial % 2 ? 0.01 : -0.3);
    const Eigen::VectorXd v = test::RandomVector(robot->nv(), rng, 2.0);
    robot->Update(q, v);
    for (const ControlContext& context : {kVelocity, kAcceleration}) {
      limits.Update(*robot, context);
      REQUIRE(limits.lb().size() == robot->nv());
      CHECK((limits.ub() - limits.lb()).minCoeff() >= 0.0);
      CHECK(std::isinf(limits.lb()[0]));  // the floating base is free
      CHECK(limits.C().rows() == 0);
      for (int j = 0; j < robot->num_joints(); ++j) {
        const int i = robot->dof_address(j);
        const double qj = q[robot->qpos_address(j)];
        const double lo = limits.lb()[i], hi = limits.ub()[i];
        const bool inside = qj >= limits.q_min()[j] && qj <= limits.q_max()[j];
        if (context.level == ControlLevel::kVelocity) {
          if (inside) {
            CHECK(lo <= 0.0);
            CHECK(hi >= 0.0);
            // Any admissible velocity keeps one step inside.
            CHECK(qj + lo * context.dt_s >= limits.q_min()[j] - 1e-12);
            CHECK(qj + hi * context.dt_s <= limits.q_max()[j] + 1e-12);
          } else if (qj < limits.q_min()[j]) {
            CHECK(lo > 0.0);      // may not move further out
            CHECK(lo <= 0.1);     // nor is it asked to come back faster than v_rec
          } else {
            CHECK(hi < 0.0);
            CHECK(hi >= -0.1);
          }
        }
      }
    }
  }
}

// q starts 0.3 rad beyond its upper limit; a task wants it to move further
// out at 1 rad/s; the solution, projected on the bounds (the minimiser of
// ||x - x_desired||^2 under box bounds), brings it back.
TEST_CASE("a joint starting outside its limits comes back inside", "[constraints]") {
  auto robot = test::LoadComan();
  const int j = robot->description().JointIndex("LKneeSag");
  const int i = robot->dof_address(j);
  const int p = robot->qpos_address(j);
  JointPositionLimits limits("joint_limits", {1.0, 0.2}, *robot);
  JointVelocityLimits speed("velocity_limits", {0.6}, *robot);
  for (const ControlContext& context : {kVelocity, kAcceleration}) {
    Eigen::VectorXd q = robot->Keyframe("home");
    Eigen::VectorXd v = Eigen::VectorXd::Zero(robot->nv());
    q[p] = limits.q_max()[j] + 0.3;
    double previous = q[p];
    int ticks = 0;
    for (; ticks < 10000 && q[p] > limits.q_max()[j]; ++ticks) {
      robot->Update(q, v);
      limits.Update(*robot, context);
      speed.Update(*robot, context);
      const double lo = std::max(limits.lb()[i], speed.lb()[i]);
      const double hi = std::min(limits.ub()[i], speed.ub()[i]);
      REQUIRE(lo <= hi);  // the two constraints together stay feasible
      const double desired = context.level == ControlLevel::kVelocity ? 1.0 : (1.0 - v[i]) / context.dt_s;
      const double x = std::clamp(desired, lo, hi);
      if (context.level == ControlLevel::kVelocity) {
        v[i] = x;
      } else {
        v[i] += x * context.dt_s;
      }
      robot->Integrate(q, v, context.dt_s, q);
      CHECK(q[p] < previous);  // strictly back towards the range
      previous = q[p];
    }
    INFO("level " << static_cast<int>(context.level) << ", ticks " << ticks);
    CHECK(q[p] <= limits.q_max()[j]);
    CHECK(ticks < 3000);  // 0.3 rad at 0.2 rad/s is 1.5 s
    CHECK(std::abs(v[i]) <= 0.6 + 1e-12);
  }
}

TEST_CASE("joint velocity bounds: the configured limit, or the URDF one", "[constraints]") {
  auto robot = test::LoadComan();
  JointVelocityLimits urdf("urdf", {}, *robot);
  JointVelocityLimits squat("squat", {0.6}, *robot);
  std::mt19937 rng(32);
  const Eigen::VectorXd v = test::RandomVector(robot->nv(), rng, 2.0);
  robot->Update(robot->Keyframe("home"), v);
  urdf.Update(*robot, kVelocity);
  squat.Update(*robot, kAcceleration);
  for (int j = 0; j < robot->num_joints(); ++j) {
    const int i = robot->dof_address(j);
    CHECK(urdf.ub()[i] == robot->description().joints[j].limits.velocity);
    CHECK(urdf.lb()[i] == -robot->description().joints[j].limits.velocity);
    // One step of the admissible accelerations ends within +-0.6 rad/s.
    CHECK(v[i] + squat.lb()[i] * 0.001 == Approx(-0.6).margin(1e-12));
    CHECK(v[i] + squat.ub()[i] * 0.001 == Approx(0.6).margin(1e-12));
  }
  squat.SetJointLimit(*robot, "LKneeSag", 0.3);
  CHECK(squat.vmax()[robot->description().JointIndex("LKneeSag")] == 0.3);
  CHECK_THROWS_AS(JointVelocityLimits("bad", {-1.0}, *robot), std::invalid_argument);
  // Relaxed before the torque limits (stage 2) when the two conflict.
  CHECK(squat.relaxation_stage() == 1);
}

TEST_CASE("Cartesian velocity limits bound the frame's twist rows", "[constraints]") {
  auto robot = test::LoadComan();
  CartesianVelocityLimits::Config config{"l_wrist", 0.2, 0.5, {0, 1, 2, 5}};
  CartesianVelocityLimits limits("hand_speed", config, *robot);
  std::mt19937 rng(33);
  const Eigen::VectorXd v = test::RandomVector(robot->nv(), rng, 1.0);
  robot->Update(test::RandomConfiguration(*robot, rng), v);
  Eigen::MatrixXd J(6, robot->nv());
  robot->FrameJacobian(robot->FrameIndex("l_wrist"), J);
  limits.Update(*robot, kVelocity);
  REQUIRE(limits.C().rows() == 4);
  CHECK((limits.C().row(3) - J.row(5)).cwiseAbs().maxCoeff() == 0.0);
  CHECK(limits.u()[0] == 0.2);
  CHECK(limits.l()[3] == -0.5);
  // Acceleration level: J (v + qdd dT) within the limits for qdd on a bound.
  limits.Update(*robot, kAcceleration);
  const model::Vector6d Jdv = robot->FrameBiasAcceleration(robot->FrameIndex("l_wrist"));
  const model::Vector6d Jv = J * v;
  CHECK(Jv[0] + (limits.u()[0] + Jdv[0]) * 0.001 == Approx(0.2).margin(1e-9));
  CHECK_THROWS_WITH(CartesianVelocityLimits("bad", {"l_hand", 1, 1, {}}, *robot),
                    Catch::Contains("l_wrist"));
  CHECK_THROWS_AS(CartesianVelocityLimits("bad", {"l_wrist", 1, 1, {2, 1}}, *robot),
                  std::invalid_argument);
}

}  // namespace
}  // namespace wbc::controllers
