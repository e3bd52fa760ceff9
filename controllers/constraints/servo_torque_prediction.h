#pragma once
// The torque the joint position servos will apply for a command x, as the
// robot reports it in its next state: the robot dynamics constraint's eq. 5
// evaluated at the acceleration the servos produce, instead of at eq. 6's
// one-tick velocity difference (which a position-servoed joint does not
// follow: its torque comes from its servo's error).
//
// The command is integrated from the model's state (q_m, v_m: robot.q(),
// robot.v(); open loop the last reference and command, closed loop the
// measured state), per joint:
//   velocity level (x = qd*):      q_ref = q_m + dT x,               qd_ref = x
//   acceleration level (x = qdd):  q_ref = q_m + dT v_m + dT^2 x,    qd_ref = v_m + dT x
// and the servo (model/servo_model.h) acts from the measured q, qd, tau at
// h = dT / substeps, the state reporting the torque of its last update:
//   tau_0 = kp (q_ref - q) + kd (qd_ref - qd)
//   qd_{i+1} = qd_i + h a,  q_{i+1} = q_i + h qd_{i+1}
//   tau_{i+1} = tau_i - kp h qd_{i+1} - kd h a              (i < substeps - 1)
// with a = (qd - qd_prev) / dT, the joint's measured acceleration over the
// last period, standing for its acceleration within the next. (The model's
// response of the accelerations to the change of torque, with the feet held
// still, was measured to move the squat's predictions by less than 0.05 N m,
// and cost 12 us a tick. The model's own acceleration is no substitute: it
// is evaluated at the reference, not where the servo's error puts the robot,
// and would be off by the gravity of that error, 1 N m on a waving arm's
// shoulder.)
//
// The last tau is affine in x: joint by joint,
//   tau_j(x) = slope_j x_{dof j} + offset_j,
//   slope = kp dT + kd (velocity level), kp dT^2 + kd dT (acceleration level),
// with the accelerations within the period (a correction of about
// kd h qdd) taken at the linearisation point x_lin = v_m (velocity level:
// the last command, open loop) or 0 (acceleration level: the command keeps
// its velocity); the coupling of x through them is neglected.
// The servo's output is clamped to the joint's effort where it acts, as the
// servo does (the slope is that of the unclamped output).

#include <vector>

#include <Eigen/Core>

#include "controllers/control_context.h"
#include "model/robot_model.h"
#include "model/servo_model.h"

namespace wbc::controllers {

class ServoTorquePrediction {
 public:
  // Throws std::invalid_argument if the servo's arrays are not num_joints
  // long, a gain is negative or substeps < 1.
  ServoTorquePrediction(const model::RobotModel& robot, model::ServoModel servo);

  // For the model's state (robot's last Update) and the measured joint
  // state q_meas (nq), v_meas (nv). No allocation.
  void Update(const model::RobotModel& robot, const ControlContext& context,
              const Eigen::Ref<const Eigen::VectorXd>& q_meas,
              const Eigen::Ref<const Eigen::VectorXd>& v_meas);
  // Forgets the last measured velocity (a new state stream).
  void Reset() { has_previous_ = false; }

  const model::ServoModel& servo() const { return servo_; }
  const Eigen::VectorXd& slope() const { return slope_; }    // (num_joints) N m per unit of x
  const Eigen::VectorXd& offset() const { return offset_; }  // (num_joints) N m
  // tau(x) (num_joints), clamped to the efforts, for the last Update.
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> tau) const;

 private:
  model::ServoModel servo_;
  std::vector<int> dof_, qpos_;
  Eigen::VectorXd effort_;                  // (num_joints) N m
  Eigen::VectorXd slope_, offset_;          // (num_joints)
  Eigen::VectorXd qd_previous_;             // (num_joints) the last measured velocity
  bool has_previous_ = false;

};

}  // namespace wbc::controllers
