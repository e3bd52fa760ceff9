// ServoTorquePrediction against wbc-sim's own joint servo: the torque the
// next state reports (the servo's last update) for a command x is what the
// prediction says, at either level.

#include "controllers/constraints/servo_torque_prediction.h"

#include <algorithm>
#include <functional>
#include <string>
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

// COMAN on wbc-sim's servo (2 substeps) with the default gains, or with
// the legs' pitch joints as stiff as coman_squat.yaml's command_gains.
struct Servoed {
  explicit Servoed(bool stiff_legs)
      : robot(test::LoadComan()),
        scene(test::SourcePath("mjcf/coman_scene.xml"), robot->joint_names()),
        servo(&scene, 2),
        gains(model::DefaultServoModel(*robot)) {
    const auto& legs = robot->description().GroupJoints("legs");
    for (const auto& joint : legs) {
      if (!stiff_legs || joint.find("Sag") == std::string::npos) continue;
      const int j = robot->description().JointIndex(joint);
      gains.kp[j] = 2000.0;
      gains.kd[j] = 20.0;
    }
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
  supervisor::JointReference ref;
};

// The joints' reference velocity at time t for a test motion: joint j's
// entry, the base's ignored.
using Motion = std::function<double(const model::RobotModel&, int j, double t)>;

struct Worst {
  double inferred = 0.0;  // the prediction as the controller uses it
  double mean = 0.0;      // the same without the measured torque (mean acceleration)
  double first = 0.0;     // the servo's first update alone
};

// The controller's use, open loop: the reference q_d integrates the
// commands, the prediction sees the measured state, the torque the state
// reports and the reference sent. Compares the predicted torque with the
// one the servo reports after the step, over 0.5 s of `motion`.
Worst Compare(ControlLevel level, const Motion& motion, bool stiff_legs) {
  const double T = 0.001;
  Servoed s(stiff_legs);
  const model::RobotModel& robot = *s.robot;
  const int n = robot.num_joints();
  ServoTorquePrediction prediction(robot, s.gains), mean(robot, s.gains);
  const ControlContext context{T, level};
  // The reference starts where the servo holds the robot (its gravity sag
  // stays in the servo's error).
  Eigen::VectorXd q_d = s.q(), v_d = Eigen::VectorXd::Zero(robot.nv());
  for (int j = 0; j < n; ++j) q_d[robot.qpos_address(j)] = s.ref.q_ref[j];
  std::vector<double> applied(n);
  s.scene.ReadAppliedTorque(applied.data());
  Worst worst;
  for (int k = 0; k < 500; ++k) {
    const Eigen::VectorXd q = s.q(), v = s.v();
    const Eigen::VectorXd tau_meas = Eigen::Map<const Eigen::VectorXd>(applied.data(), n);
    s.robot->Update(q_d, v_d);
    prediction.Update(robot, context, {q, v, tau_meas, k * T});
    mean.Update(robot, context, {q, v, Eigen::VectorXd(), k * T});
    // x: the motion's joint velocity (or what reaches it in a tick), the base's as measured.
    Eigen::VectorXd x = level == ControlLevel::kVelocity ? v : Eigen::VectorXd::Zero(robot.nv());
    for (int j = 0; j < n; ++j) {
      const int va = robot.dof_address(j);
      const double target = motion(robot, j, (k + 1) * T);
      x[va] = level == ControlLevel::kVelocity ? target : (target - v_d[va]) / T;
    }
    Eigen::VectorXd tau(n), tau_mean(n), first(n), q_ref(n), qd_ref(n);
    prediction.Predict(x, tau);
    mean.Predict(x, tau_mean);
    for (int j = 0; j < n; ++j) {
      const int qa = robot.qpos_address(j), va = robot.dof_address(j);
      qd_ref[j] = level == ControlLevel::kVelocity ? x[va] : v_d[va] + T * x[va];
      q_ref[j] = q_d[qa] + T * qd_ref[j];
      s.ref.q_ref[j] = q_ref[j];
      s.ref.qd_ref[j] = qd_ref[j];
      first[j] = s.gains.kp[j] * (q_ref[j] - q[qa]) + s.gains.kd[j] * (qd_ref[j] - v[va]);
    }
    prediction.SetSentReference(q_ref, qd_ref);
    mean.SetSentReference(q_ref, qd_ref);
    s.servo.Advance(s.ref);
    s.scene.ReadAppliedTorque(applied.data());
    for (int j = 0; j < n; ++j) {
      worst.inferred = std::max(worst.inferred, std::abs(tau[j] - applied[j]));
      worst.mean = std::max(worst.mean, std::abs(tau_mean[j] - applied[j]));
      worst.first = std::max(worst.first, std::abs(first[j] - applied[j]));
    }
    // The reference integrates the command, as the daemon's does.
    for (int j = 0; j < n; ++j) {
      q_d[robot.qpos_address(j)] = q_ref[j];
      v_d[robot.dof_address(j)] = qd_ref[j];
    }
    q_d.head(7) = q.head(7);
  }
  return worst;
}

bool InGroup(const model::RobotModel& robot, const std::string& group, int j) {
  const auto& joints = robot.description().GroupJoints(group);
  return std::find(joints.begin(), joints.end(), robot.joint_names()[j]) != joints.end();
}

const char* Name(ControlLevel level) {
  return level == ControlLevel::kVelocity ? "velocity" : "acceleration";
}

// Compare at both levels: the prediction within 0.1 N m of the applied
// torque, and better than `rival` (another Worst field) by at least 2x.
void CheckAtBothLevels(const Motion& motion, bool stiff_legs, const char* what, double Worst::*rival) {
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    const Worst w = Compare(level, motion, stiff_legs);
    INFO(Name(level) << " level");
    WARN("servo prediction, " << what << ": worst |predicted - applied| " << w.inferred
         << " N m over 0.5 s (at the mean acceleration: " << w.mean
         << ", the first update alone: " << w.first << ")");
    CHECK(w.inferred < 0.1);
    CHECK(w.*rival > 2 * w.inferred);
  }
}

// The arms and the waist wave (0.3 rad/s peaks at 2 Hz, ramped in over
// 0.1 s) and shake the whole robot while it stands, the legs held (the feet
// held by MuJoCo's soft contacts).
TEST_CASE("the servo prediction is the torque the simulated servo reports next", "[constraints][torque]") {
  const Motion wave = [](const model::RobotModel& robot, int j, double t) {
    if (InGroup(robot, "legs", j)) return 0.0;
    return 0.3 * std::sin(2 * M_PI * 2.0 * t + 0.3 * j) * std::min(1.0, t / 0.1);
  };
  CheckAtBothLevels(wave, false, "waving", &Worst::first);
}

// The legs bend under the robot's weight (knees at up to 0.5 rad/s, hips and
// ankles at half of it the other way) on the squat's stiff pitch servos
// (kp 2000, kd 20), which alternate between their substeps: the reported
// torque shows it.
TEST_CASE("the servo prediction follows the servo's substeps on loaded, moving legs", "[constraints][torque]") {
  const Motion bend = [](const model::RobotModel& robot, int j, double t) {
    const std::string& name = robot.joint_names()[j];
    const double v = 0.5 * std::min(1.0, t / 0.2);
    if (name.find("KneeSag") != std::string::npos) return v;
    if (name.find("HipSag") != std::string::npos || name.find("AnkSag") != std::string::npos)
      return -0.5 * v;
    return 0.0;
  };
  CheckAtBothLevels(bend, true, "bending", &Worst::mean);
}

}  // namespace
}  // namespace wbc::controllers
