// ServoTorquePrediction against wbc-sim's own joint servo: the torque the
// next state reports (the servo's last update) for a command x is what the
// prediction says, at either level.

#include "controllers/constraints/servo_torque_prediction.h"

#include <algorithm>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "model/servo_model.h"
#include "sim/joint_servo.h"
#include "sim/sim_scene.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

struct Servoed {
  Servoed()
      : robot(test::LoadComan()),
        scene(test::SourcePath("mjcf/coman_scene.xml"), robot->joint_names()),
        servo(&scene, 2),
        gains(model::DefaultServoModel(*robot)) {
    scene.ResetToHome();
    ref.Resize(scene.num_joints());
    for (int j = 0; j < scene.num_joints(); ++j) {
      ref.q_ref[j] = scene.home_q()[j];
      ref.kp[j] = gains.kp[j];
      ref.kd[j] = gains.kd[j];
    }
    for (int k = 0; k < 1000; ++k) servo.Advance(ref);  // settle on the feet
  }
  Eigen::VectorXd q() const { return Eigen::Map<const Eigen::VectorXd>(scene.data()->qpos, robot->nq()); }
  Eigen::VectorXd v() const { return Eigen::Map<const Eigen::VectorXd>(scene.data()->qvel, robot->nv()); }

  std::unique_ptr<model::RobotModel> robot;
  sim::SimScene scene;
  sim::JointServo servo;
  model::ServoModel gains;
  sim::JointReference ref;
};

// The controller's use: open loop, the reference q_d integrated from the
// commands, here a smooth motion of the arms and the waist (0.3 rad/s peaks
// at 2 Hz) that shakes the whole robot while it stands (the legs held; the
// feet held by MuJoCo's soft contacts, not the prediction's rigid ones).
TEST_CASE("the servo prediction is the torque the simulated servo reports next", "[constraints][torque]") {
  const double T = 0.001;
  // The joints' reference velocity: 0.3 rad/s at 2 Hz, ramped in over 0.1 s.
  auto velocity = [](int j, double t) {
    return 0.3 * std::sin(2 * M_PI * 2.0 * t + 0.3 * j) * std::min(1.0, t / 0.1);
  };
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    Servoed s;
    const model::RobotModel& robot = *s.robot;
    const int n = robot.num_joints();
    ServoTorquePrediction prediction(robot, s.gains);
    const ControlContext context{T, level};
    // The reference starts where the servo holds the robot (its gravity sag
    // stays in the servo's error).
    Eigen::VectorXd q_d = s.q(), v_d = Eigen::VectorXd::Zero(robot.nv());
    for (int j = 0; j < n; ++j) q_d[robot.qpos_address(j)] = s.ref.q_ref[j];
    std::vector<double> applied(n);
    double worst = 0.0, worst_first_update = 0.0;
    for (int k = 0; k < 500; ++k) {
      const Eigen::VectorXd q = s.q(), v = s.v();
      s.robot->Update(q_d, v_d);
      prediction.Update(robot, context, q, v);
      // x: the joints' smooth velocity (or its derivative), the base's as measured.
      Eigen::VectorXd x = level == ControlLevel::kVelocity ? v : Eigen::VectorXd::Zero(robot.nv());
      const auto& legs = robot.description().GroupJoints("legs");
      for (int j = 0; j < n; ++j) {
        if (std::find(legs.begin(), legs.end(), robot.joint_names()[j]) != legs.end()) {
          x[robot.dof_address(j)] = 0.0;
          continue;
        }
        const double t = (k + 1) * T;
        x[robot.dof_address(j)] = level == ControlLevel::kVelocity
                                      ? velocity(j, t)
                                      : (velocity(j, t) - v_d[robot.dof_address(j)]) / T;
      }
      Eigen::VectorXd tau(n), first(n);
      prediction.Predict(x, tau);
      for (int j = 0; j < n; ++j) {
        const int qa = robot.qpos_address(j), va = robot.dof_address(j);
        s.ref.qd_ref[j] = level == ControlLevel::kVelocity ? x[va] : v_d[va] + T * x[va];
        s.ref.q_ref[j] = q_d[qa] + T * (level == ControlLevel::kVelocity ? x[va] : v_d[va] + T * x[va]);
        first[j] = s.gains.kp[j] * (s.ref.q_ref[j] - q[qa]) + s.gains.kd[j] * (s.ref.qd_ref[j] - v[va]);
      }
      s.servo.Advance(s.ref);
      s.scene.ReadAppliedTorque(applied.data());
      for (int j = 0; j < n; ++j) {
        worst = std::max(worst, std::abs(tau[j] - applied[j]));
        worst_first_update = std::max(worst_first_update, std::abs(first[j] - applied[j]));
      }
      // The reference integrates the command, as the daemon's does.
      for (int j = 0; j < n; ++j) {
        const int qa = robot.qpos_address(j), va = robot.dof_address(j);
        q_d[qa] = s.ref.q_ref[j];
        v_d[va] = s.ref.qd_ref[j];
      }
      q_d.head(7) = q.head(7);
    }
    INFO((level == ControlLevel::kVelocity ? "velocity" : "acceleration") << " level");
    WARN("servo prediction: worst |predicted - applied| " << worst << " N m over 0.5 s (the first "
         "update alone: " << worst_first_update << " N m)");
    // Measured: 0.08 N m worst, the first update alone 0.21 N m.
    CHECK(worst < 0.1);
    CHECK(worst_first_update > 2 * worst);
  }
}

}  // namespace
}  // namespace wbc::controllers
