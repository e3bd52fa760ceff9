#pragma once
// The one place where a task's (J, e, feed-forward, Jdot v) and its
// TaskConfig become weighted least-squares rows A x ~= b.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/control_context.h"
#include "controllers/tasks/task.h"
#include "model/robot_model.h"

namespace wbc::controllers {

// The weighted rows of one task. The weight is applied here, as its square
// root, to both A and b, so that
//   ||A x - b||^2 = w ||S (J x - target)||^2
// with S the row selection (config.indices); consumers never weight again.
// An inactive task has 0 rows.
struct TaskRows {
  Eigen::MatrixXd A;  // (m x nv) sqrt(w) S J, disabled joint columns zero
  Eigen::VectorXd b;  // (m)      sqrt(w) S target
  double weight = 1.0;  // w, the weight already applied (for reporting)

  int rows() const { return static_cast<int>(A.rows()); }
  // ||A x - b||^2 (already weighted). x (nv). No allocation.
  double Residual(const Eigen::Ref<const Eigen::VectorXd>& x) const;
};

// Builds the rows of `task` (after its Update) for the decision variable of
// `context.level`, the selected rows i of config.indices (all when empty):
//
//   velocity:      A = J,  b = xdot_ff + (lambda / dT) e
//   acceleration:  A = J,  b = a_ff + kd (xdot_ff - J v) + kp e - Jdot v
//
// then multiplies both by sqrt(weight) and zeroes the columns `disabled_dofs`
// of A (a disabled joint may not move to serve this task). v (nv) is the
// current generalised velocity (only read at acceleration level). An inactive
// task gives 0 rows. Allocates only when the row count or nv changes.
//
// Preconditions: task.jacobian() is (dim x nv) with nv = v.size() and the
// vectors have dim entries; indices are strictly increasing in [0, dim);
// disabled_dofs are in [0, nv); context.dt_s > 0. Throws
// std::invalid_argument naming the task otherwise (the stack loader checks
// these at load time, so the throw marks a broken invariant).
void BuildTaskRows(const Task& task, const std::vector<int>& disabled_dofs,
                   const Eigen::Ref<const Eigen::VectorXd>& v,
                   const ControlContext& context, TaskRows& out);

// As above, with v = robot.v() and the disabled dofs taken from
// config.disabled_joints: joint name -> robot.description().JointIndex(name)
// -> robot.dof_address(joint). No allocation once sizes are stable.
// Throws std::invalid_argument (from JointIndex) for an unknown joint name.
void BuildTaskRows(const Task& task, const model::RobotModel& robot,
                   const ControlContext& context, TaskRows& out);

// The dofs (columns) of `joint_names`, in the order given; appended to `out`
// after clearing it (no allocation when its capacity suffices). Throws
// std::invalid_argument listing the known joints for an unknown name.
void MapJointsToDofs(const std::vector<std::string>& joint_names,
                     const model::RobotModel& robot, std::vector<int>& out);

}  // namespace wbc::controllers
