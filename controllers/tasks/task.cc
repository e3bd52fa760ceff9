#include "controllers/tasks/task.h"

namespace wbc::controllers {

Task::Task(TaskConfig config, int dim)
    : config_(std::move(config)),
      dim_(dim),
      e_(Eigen::VectorXd::Zero(dim)),
      xdot_ff_(Eigen::VectorXd::Zero(dim)),
      a_ff_(Eigen::VectorXd::Zero(dim)),
      Jdot_v_(Eigen::VectorXd::Zero(dim)) {}

}  // namespace wbc::controllers
