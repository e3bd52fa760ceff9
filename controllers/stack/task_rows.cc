#include "controllers/stack/task_rows.h"

#include <cmath>
#include <stdexcept>

namespace wbc::controllers {
namespace {

// Rows of `task` with gains and weight applied, no joint mask.
void BuildUnmaskedRows(const Task& task, const Eigen::Ref<const Eigen::VectorXd>& v,
                       const ControlContext& context, TaskRows& out) {
  const TaskConfig& config = task.config();
  const Eigen::MatrixXd& J = task.jacobian();
  const int nv = static_cast<int>(J.cols());
  const int dim = task.dim();
  if (!config.active) {
    out.A.resize(0, nv);
    out.b.resize(0);
    out.weight = config.weight;
    return;
  }
  if (J.rows() != dim || task.error().size() != dim || task.feedforward().size() != dim ||
      task.feedforward_acceleration().size() != dim || task.bias_acceleration().size() != dim) {
    throw std::invalid_argument("task '" + task.name() + "': jacobian has " +
                                std::to_string(J.rows()) + " rows and the vectors " +
                                std::to_string(task.error().size()) + " entries, expected dim " +
                                std::to_string(dim) + "; Update() must fill them");
  }
  if (context.level == ControlLevel::kAcceleration && v.size() != nv) {
    throw std::invalid_argument("task '" + task.name() + "': jacobian has " +
                                std::to_string(nv) + " columns but v has " +
                                std::to_string(v.size()) + " entries");
  }
  if (!(context.dt_s > 0.0)) {
    throw std::invalid_argument("control period dt_s must be > 0, got " +
                                std::to_string(context.dt_s));
  }
  const std::vector<int>& indices = config.indices;
  const int m = indices.empty() ? dim : static_cast<int>(indices.size());
  for (int k = 0; k < static_cast<int>(indices.size()); ++k) {
    const int i = indices[k];
    if (i < 0 || i >= dim || (k > 0 && i <= indices[k - 1])) {
      throw std::invalid_argument("task '" + task.name() + "': indices must be strictly "
                                  "increasing in [0, " + std::to_string(dim) + "), got " +
                                  std::to_string(i) + " at position " + std::to_string(k));
    }
  }
  out.A.resize(m, nv);
  out.b.resize(m);
  out.weight = config.weight;
  const double sqrt_w = std::sqrt(config.weight);
  const bool velocity = context.level == ControlLevel::kVelocity;
  const double gain = config.lambda / context.dt_s;
  for (int r = 0; r < m; ++r) {
    const int i = indices.empty() ? r : indices[r];
    out.A.row(r) = sqrt_w * J.row(i);
    double target;
    if (velocity) {
      target = task.feedforward()(i) + gain * task.error()(i);
    } else {
      const double Jv = J.row(i).dot(v);
      target = task.feedforward_acceleration()(i) + config.kd * (task.feedforward()(i) - Jv) +
               config.kp * task.error()(i) - task.bias_acceleration()(i);
    }
    out.b(r) = sqrt_w * target;
  }
}

void ZeroColumn(const Task& task, int dof, TaskRows& out) {
  if (dof < 0 || dof >= out.A.cols()) {
    throw std::invalid_argument("task '" + task.name() + "': disabled dof " +
                                std::to_string(dof) + " is outside [0, " +
                                std::to_string(out.A.cols()) + ")");
  }
  out.A.col(dof).setZero();
}

}  // namespace

double TaskRows::Residual(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    const double r = A.row(i).dot(x) - b(i);
    sum += r * r;
  }
  return sum;
}

void BuildTaskRows(const Task& task, const std::vector<int>& disabled_dofs,
                   const Eigen::Ref<const Eigen::VectorXd>& v, const ControlContext& context,
                   TaskRows& out) {
  BuildUnmaskedRows(task, v, context, out);
  if (out.rows() == 0) return;
  for (int dof : disabled_dofs) ZeroColumn(task, dof, out);
}

void BuildTaskRows(const Task& task, const model::RobotModel& robot,
                   const ControlContext& context, TaskRows& out) {
  BuildUnmaskedRows(task, robot.v(), context, out);
  if (out.rows() == 0) return;
  for (const std::string& name : task.config().disabled_joints) {
    ZeroColumn(task, robot.dof_address(robot.description().JointIndex(name)), out);
  }
}

void MapJointsToDofs(const std::vector<std::string>& joint_names,
                     const model::RobotModel& robot, std::vector<int>& out) {
  out.clear();
  for (const std::string& name : joint_names) {
    out.push_back(robot.dof_address(robot.description().JointIndex(name)));
  }
}

}  // namespace wbc::controllers
