#pragma once
// The robot's joint position servos, as the controller sends them commands:
// per joint, between two commands (one control period dT), `substeps`
// updates of
//
//   tau = clamp(kp (q_ref - q) + kd (qd_ref - qd), -effort, effort)
//
// at dT / substeps each, from the joint's measured q, qd (wbc-sim's
// JointServo, sim/joint_servo.h, runs exactly this; a real robot's
// low-level servo runs its own rate). The gains are those of every
// command; the rate is a property of the robot (the stack file's
// servo_rate_hz).

#include <Eigen/Core>

#include "model/robot_model.h"

namespace wbc::model {

struct ServoModel {
  Eigen::VectorXd kp;  // (num_joints) N m/rad, >= 0
  Eigen::VectorXd kd;  // (num_joints) N m s/rad, >= 0
  int substeps = 2;    // servo updates per control period, >= 1
};

// kp = 20 N m/rad and kd = 0.02 N m s/rad per N m of the joint's URDF
// effort limit (1000 / 1 on COMAN's 50 N m joints, its XBot gains; 100 /
// 0.1 on its 5 N m forearm and wrist joints), 2 substeps (wbc-sim's
// default: a 2 kHz servo at a 1 kHz control rate). A servo updated every h
// s damps explicitly, and is unstable on a joint whose inertia is below
// kd h / 2: kd 10 (0.2 per N m) is unstable at 2 kHz on COMAN's shoulder
// yaw with the arm stretched (its inertia about the arm's axis about
// 0.002 kg m^2, below 10 * 0.0005 / 2), a 1 kHz oscillation growing until
// the joint saturates.
// The joints' own damping (the MJCF's) does the rest.
ServoModel DefaultServoModel(const RobotModel& robot);

}  // namespace wbc::model
