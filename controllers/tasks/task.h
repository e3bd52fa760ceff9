#pragma once
// A task: an error e (dim) and its Jacobian J (dim x nv), plus what it wants
// the error to do. The shared code in task_rows.h turns that into rows
// A x ~= b with the task's gains, row selection, joint mask and weight:
//
//   velocity level:      J x = xdot_ff + (lambda / dT) e
//   acceleration level:  J x = a_ff + Kd (xdot_ff - J v) + Kp e - Jdot v
//
// Subclasses implement Update() only; they never apply gains or masks.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/control_context.h"
#include "model/robot_model.h"

namespace wbc::controllers {

// Settings every task has; valid ranges are checked by the stack loader.
struct TaskConfig {
  std::string name;
  double lambda = 1.0;        // velocity-level gain, in (0, 1]
  double kp = 100.0;          // acceleration-level stiffness, 1/s^2, >= 0
  double kd = 20.0;           // acceleration-level damping, 1/s, >= 0
  double weight = 1.0;        // scalar weight of every row, > 0
  std::vector<int> indices;   // rows kept (empty: all), strictly increasing
  std::vector<std::string> disabled_joints;  // columns zeroed (actuated joints)
  bool active = true;
};

class Task {
 public:
  Task(TaskConfig config, int dim);
  virtual ~Task() = default;

  // Recomputes jacobian(), error(), feedforward() and, at acceleration level,
  // bias_acceleration() for the state last given to `robot`.
  virtual void Update(const model::RobotModel& robot, const ControlContext& context) = 0;

  const TaskConfig& config() const { return config_; }
  TaskConfig& mutable_config() { return config_; }
  const std::string& name() const { return config_.name; }
  int dim() const { return dim_; }  // before row selection

  const Eigen::MatrixXd& jacobian() const { return J_; }         // (dim x nv)
  const Eigen::VectorXd& error() const { return e_; }            // (dim)
  const Eigen::VectorXd& feedforward() const { return xdot_ff_; }  // (dim) rate
  const Eigen::VectorXd& feedforward_acceleration() const { return a_ff_; }  // (dim)
  const Eigen::VectorXd& bias_acceleration() const { return Jdot_v_; }  // (dim)

 protected:
  TaskConfig config_;
  int dim_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd e_, xdot_ff_, a_ff_, Jdot_v_;
};

}  // namespace wbc::controllers
