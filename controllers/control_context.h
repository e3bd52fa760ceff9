#pragma once
// What every task and constraint needs to know about the tick besides the
// model's state: the time step, whether the unknown is qd* or qdd, and what
// the robot measured.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace wbc::controllers {

enum class ControlLevel {
  kVelocity,      // x = qd* (nv), rad/s (and m/s for the base)
  kAcceleration,  // x = qdd (nv)
};

// What the robot reported for this tick and what its servos were sent
// last: the per-tick input of the constraints that read the robot rather
// than the model (TorqueLimits). The caller (the daemon's controller) fills
// it before each Stack::Solve; no allocation once sized.
struct Measurements {
  bool has_joint_state = false;
  Eigen::VectorXd q, v;       // (nq), (nv), measured
  Eigen::VectorXd tau;        // (num_joints), URDF order, the torques applied
  double t_s = 0.0;           // when they were measured
  bool has_sent_reference = false;
  Eigen::VectorXd q_ref, qd_ref;  // (num_joints) the last command the servos got
  // The force/torque sensors, fixed at load: frame names, and per frame the
  // wrench the environment applies, [force; torque] in the sensor frame,
  // and whether this tick's state carried it.
  std::vector<std::string> wrench_frames;
  std::vector<Eigen::Matrix<double, 6, 1>> wrenches;
  std::vector<char> wrench_measured;
};

struct ControlContext {
  double dt_s = 0.001;  // control period dT, > 0
  ControlLevel level = ControlLevel::kVelocity;
  const Measurements* measured = nullptr;  // nullptr: nothing measured (tools, tests)
};

}  // namespace wbc::controllers
