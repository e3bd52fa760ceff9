#include "controllers/tasks/postural_task.h"

#include <stdexcept>

namespace wbc::controllers {

PosturalTask::PosturalTask(TaskConfig task_config, const model::RobotModel& robot)
    : Task(std::move(task_config), robot.num_joints()) {
  const int n = robot.num_joints();
  J_ = Eigen::MatrixXd::Zero(n, robot.nv());
  qpos_.resize(n);
  for (int j = 0; j < n; ++j) {
    J_(j, robot.dof_address(j)) = 1.0;
    qpos_[j] = robot.qpos_address(j);
  }
  q_target_ = Eigen::VectorXd::Zero(n);
  qd_ff_ = Eigen::VectorXd::Zero(n);
}

void PosturalTask::SetTarget(const Eigen::Ref<const Eigen::VectorXd>& q_target,
                             const Eigen::Ref<const Eigen::VectorXd>& qd_ff) {
  if (q_target.size() != dim_ || (qd_ff.size() != 0 && qd_ff.size() != dim_)) {
    throw std::invalid_argument("postural task '" + name() + "': target needs " +
                                std::to_string(dim_) + " entries (one per actuated joint), got " +
                                std::to_string(q_target.size()));
  }
  q_target_ = q_target;
  if (qd_ff.size() == 0) {
    qd_ff_.setZero();
  } else {
    qd_ff_ = qd_ff;
  }
  target_set_ = true;
}

void PosturalTask::CaptureTarget(const model::RobotModel& robot) {
  for (int j = 0; j < dim_; ++j) q_target_[j] = robot.q()[qpos_[j]];
  qd_ff_.setZero();
  target_set_ = true;
}

void PosturalTask::SetJointTarget(const model::RobotModel& robot, const std::string& joint,
                                  double q_rad) {
  const int j = robot.description().JointIndex(joint);
  if (!target_set_) CaptureTarget(robot);
  q_target_[j] = q_rad;
}

void PosturalTask::Update(const model::RobotModel& robot, const ControlContext& /*context*/) {
  if (!target_set_) CaptureTarget(robot);
  for (int j = 0; j < dim_; ++j) e_[j] = q_target_[j] - robot.q()[qpos_[j]];
  xdot_ff_ = qd_ff_;
  // J is constant (set at construction); Jdot v = 0 and a_ff = 0.
}

}  // namespace wbc::controllers
