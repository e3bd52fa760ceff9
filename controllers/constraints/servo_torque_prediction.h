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
//   qdd_i = qdd_meas + A (tau_i - tau_meas)
//   qd_{i+1} = qd_i + h qdd_i,  q_{i+1} = q_i + h qd_{i+1}
//   tau_{i+1} = tau_i - kp h qd_{i+1} - kd h qdd_i          (i < substeps - 1)
// where qdd_meas = (qd - qd_prev) / dT is the joints' measured acceleration
// over the last period, under the torques tau_meas the last state reported,
// and A the response of the joint accelerations to a change of joint
// torque with the contact frames held still (model/rigid_contact_dynamics.h,
// at the model's state). Only the change goes through the model: the model
// is evaluated at the reference, not where the servo's error puts the
// robot, and its acceleration there would be off by the gravity of that
// error (an arm wave: 1 N m on a shoulder).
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
#include "model/rigid_contact_dynamics.h"
#include "model/robot_model.h"
#include "model/servo_model.h"

namespace wbc::controllers {

class ServoTorquePrediction {
 public:
  // contact_frames: RobotModel frames held still during a period (the feet).
  // Throws std::invalid_argument if the servo's arrays are not num_joints
  // long, a gain is negative or substeps < 1.
  ServoTorquePrediction(const model::RobotModel& robot, model::ServoModel servo,
                        std::vector<int> contact_frames);

  // For the model's state (robot's last Update) and the measured joint
  // state q_meas (nq), v_meas (nv), tau_meas (num_joints, the torque the
  // state reports). No allocation.
  void Update(const model::RobotModel& robot, const ControlContext& context,
              const Eigen::Ref<const Eigen::VectorXd>& q_meas,
              const Eigen::Ref<const Eigen::VectorXd>& v_meas,
              const Eigen::Ref<const Eigen::VectorXd>& tau_meas);
  // Forgets the last measured velocity (a new state stream).
  void Reset() { has_previous_ = false; }

  const model::ServoModel& servo() const { return servo_; }
  const Eigen::VectorXd& slope() const { return slope_; }    // (num_joints) N m per unit of x
  const Eigen::VectorXd& offset() const { return offset_; }  // (num_joints) N m
  // tau(x) (num_joints), clamped to the efforts, for the last Update.
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> tau) const;

 private:
  model::ServoModel servo_;
  model::RigidContactDynamics dynamics_;
  std::vector<int> dof_, qpos_;
  Eigen::VectorXd effort_;                  // (num_joints) N m
  Eigen::VectorXd slope_, offset_;          // (num_joints)
  Eigen::VectorXd qd_previous_;             // (num_joints) the last measured velocity
  bool has_previous_ = false;
  // Scratch: the servo's unclamped output, the joint velocity along the
  // period and the measured acceleration (num_joints); a force change and
  // its acceleration (nv).
  Eigen::VectorXd servo_out_, qd_, qdd_meas_, df_, dqdd_;
};

}  // namespace wbc::controllers
