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
// with a the joint's acceleration over the substeps before the last. The
// servo's own substeps make it alternate: a stiff servo on a light joint
// accelerates it in the first substep and brakes it in the last (the
// squat's knee at the bottom: +47 and -42 rad/s^2 around a mean of 2.6,
// which would put the reported torque 0.47 N m off a prediction at the
// mean). The reported torque shows it: it is tau_{S-1} of the period that
// just ended, whose reference (SetSentReference) and start state are
// known, so a is what makes the recursion above reproduce it,
//   a = (kp (q_ref' - q' - n h qd') + kd (qd_ref' - qd') - tau_meas)
//       / (kp h^2 n (n + 1) / 2 + kd n h),        n = substeps - 1,
// (primes: the last period), taken to repeat in the next period. Without
// that (a single substep, a clamped or unservoed joint, no measured torque)
// a is the measured mean acceleration (qd - qd') / dT; and without a last
// state one period before (the first state, or after a gap of more than
// 1.5 dT: the servos held something else meanwhile) a is 0.
// The inference absorbs whatever else makes the last torque differ from
// the model (the mean acceleration's change, friction a torque sensor
// sees), one period late. (The model's response of the accelerations to
// the change of torque, with the feet held still, is left out: it changes
// the squat's predictions by less than 0.05 N m and costs time every tick.
// The model's own acceleration is not used either: it is evaluated at the
// reference, not where the servo's error puts the robot, and would be off
// by the gravity of that error, 1 N m on a waving arm's shoulder.)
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

  // The measured joint state the servos act from: q (nq), v (nv), the
  // torque the state reports (num_joints; empty when there is none), and
  // the time it was measured (s, any origin).
  struct Measured {
    Eigen::Ref<const Eigen::VectorXd> q, v, tau;
    double t_s;
  };
  // For the model's state (robot's last Update) and the measured state.
  // No allocation.
  void Update(const model::RobotModel& robot, const ControlContext& context,
              const Measured& measured);
  // The reference the servos were sent after the last Update, with the
  // gains of the servo model (num_joints, URDF order). No allocation.
  void SetSentReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                        const Eigen::Ref<const Eigen::VectorXd>& qd_ref);
  // Forgets the last state and reference (a new state stream).
  void Reset() { has_previous_ = has_sent_ = false; }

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
  // The last measured state (num_joints) and the reference sent after it.
  Eigen::VectorXd q_previous_, qd_previous_;
  Eigen::VectorXd q_ref_sent_, qd_ref_sent_;
  double t_previous_s_ = 0.0;
  bool has_previous_ = false, has_sent_ = false;

};

}  // namespace wbc::controllers
