#include "controllers/tasks/com_task.h"

namespace wbc::controllers {

ComTask::ComTask(TaskConfig task_config, const model::RobotModel& robot)
    : Task(std::move(task_config), 3) {
  J_ = Eigen::MatrixXd::Zero(3, robot.nv());
}

void ComTask::SetTarget(const Eigen::Vector3d& p_WT, const Eigen::Vector3d& v_ff) {
  p_WT_ = p_WT;
  v_ff_ = v_ff;
  target_set_ = true;
}

void ComTask::SetTargetAcceleration(const Eigen::Vector3d& a_ff) { a_ff_target_ = a_ff; }

void ComTask::Update(const model::RobotModel& robot, const ControlContext& context) {
  p_WCoM_ = robot.CenterOfMass();
  robot.CenterOfMassJacobian(J_);
  if (context.level == ControlLevel::kAcceleration) {
    Jdot_v_ = robot.CenterOfMassBiasAcceleration();
  } else {
    Jdot_v_.setZero();
  }
  if (!target_set_) {
    p_WT_ = p_WCoM_;
    v_ff_.setZero();
    target_set_ = true;
  }
  e_ = p_WT_ - p_WCoM_;
  xdot_ff_ = v_ff_;
  a_ff_ = a_ff_target_;
}

}  // namespace wbc::controllers
