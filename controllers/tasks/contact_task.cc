#include "controllers/tasks/contact_task.h"

#include "controllers/tasks/pose_error.h"

namespace wbc::controllers {

ContactTask::ContactTask(TaskConfig task_config, Config config, const model::RobotModel& robot)
    : Task(std::move(task_config), 6), cfg_(std::move(config)),
      frame_(robot.FrameIndex(cfg_.distal_link)) {
  J_ = Eigen::MatrixXd::Zero(6, robot.nv());
}

void ContactTask::SetReference(const Eigen::Isometry3d& X_ref) {
  X_ref_ = X_ref;
  reference_set_ = true;
}

void ContactTask::Update(const model::RobotModel& robot, const ControlContext& context) {
  const bool active = config_.active;
  if (active && !was_active_) reference_set_ = false;  // (re-)activated: capture anew
  was_active_ = active;

  const Eigen::Isometry3d X_WF = robot.FramePose(frame_);
  robot.FrameJacobian(frame_, J_);
  if (!reference_set_) {
    X_ref_ = X_WF;
    reference_set_ = true;
  }
  if (cfg_.drift_correction) {
    e_ = PoseError(X_ref_, X_WF);
  } else {
    e_.setZero();
  }
  xdot_ff_.setZero();
  a_ff_.setZero();
  if (context.level == ControlLevel::kAcceleration) {
    Jdot_v_ = robot.FrameBiasAcceleration(frame_);
  } else {
    Jdot_v_.setZero();
  }
}

}  // namespace wbc::controllers
