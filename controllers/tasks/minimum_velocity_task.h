#pragma once
// The smallest motion, nv-D: J = I (nv x nv), e = 0, no feed-forward,
// Jdot v = 0. Through BuildTaskRows this is
//   velocity level:      min ||qd*||^2
//   acceleration level:  min ||qdd + kd v||^2  (damping towards rest;
//                        kd = 0 gives the minimum acceleration task).

#include "controllers/tasks/task.h"

namespace wbc::controllers {

class MinimumVelocityTask : public Task {
 public:
  MinimumVelocityTask(TaskConfig task_config, const model::RobotModel& robot);
  void Update(const model::RobotModel& robot, const ControlContext& context) override;
};

}  // namespace wbc::controllers
