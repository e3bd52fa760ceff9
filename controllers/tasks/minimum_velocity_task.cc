#include "controllers/tasks/minimum_velocity_task.h"

namespace wbc::controllers {

MinimumVelocityTask::MinimumVelocityTask(TaskConfig task_config, const model::RobotModel& robot)
    : Task(std::move(task_config), robot.nv()) {
  J_ = Eigen::MatrixXd::Identity(robot.nv(), robot.nv());
}

void MinimumVelocityTask::Update(const model::RobotModel& /*robot*/,
                                 const ControlContext& /*context*/) {
  // J, e, feed-forward and Jdot v are constant (identity and zeros).
}

}  // namespace wbc::controllers
