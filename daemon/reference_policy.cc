#include "daemon/reference_policy.h"

#include <algorithm>
#include <sstream>

#include "controllers/tasks/contact_task.h"
#include "model/frame_reach.h"

namespace wbc::daemon {
namespace {

std::string Metres(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x << " m";
  return out.str();
}

// The actuated joint of that name, or nullptr (the task or constraint
// applying the reference refuses an unknown one, with the known names).
const model::ActuatedJoint* FindJoint(const model::RobotDescription& d, const std::string& name) {
  const auto j = std::find_if(d.joints.begin(), d.joints.end(),
                              [&](const model::ActuatedJoint& a) { return a.name == name; });
  return j == d.joints.end() ? nullptr : &*j;
}

bool ControlsPosition(const controllers::TaskConfig& config) {
  if (config.indices.empty()) return true;
  return std::any_of(config.indices.begin(), config.indices.end(), [](int i) { return i < 3; });
}

}  // namespace

ReferencePolicy::ReferencePolicy(const model::RobotModel& robot, const controllers::LoadedStack& stack)
    : robot_(robot), stack_(stack), limits_(stack.references) {
  std::vector<const controllers::ContactTask*> contacts;
  for (const auto& [name, task] : stack.tasks) {
    file_weights_[name] = task->config().weight;
    if (auto* contact = dynamic_cast<const controllers::ContactTask*>(task)) contacts.push_back(contact);
  }
  for (const auto& [name, task] : stack.tasks) {
    auto* cartesian = dynamic_cast<const controllers::CartesianTask*>(task);
    if (cartesian == nullptr) continue;
    TargetBounds& bounds = targets_[cartesian];
    bounds.positions = ControlsPosition(cartesian->config());
    const int distal = robot.FrameIndex(cartesian->cartesian_config().distal_link);
    if (!cartesian->world_base()) {
      const int base = robot.FrameIndex(cartesian->cartesian_config().base_link);
      bounds.anchors.push_back({base, model::FrameReach(robot, base, distal), nullptr});
      continue;
    }
    for (const controllers::ContactTask* contact : contacts) {
      if (contact->frame() == distal) continue;  // a foot's own target is not bounded by itself
      bounds.anchors.push_back({contact->frame(), model::FrameReach(robot, contact->frame(), distal), contact});
    }
  }
}

std::string ReferencePolicy::CheckTarget(const controllers::CartesianTask& task,
                                         const Eigen::Vector3d& p_goal, bool has_pose) const {
  const auto it = targets_.find(&task);
  if (it == targets_.end() || !it->second.positions) return "";
  if (!has_pose) {
    return "no state of this session answered yet: a target is checked against the robot's pose";
  }
  const Eigen::Vector3d p_held =
      (task.has_target() ? task.target() : task.pose()).translation();
  const double step = (p_goal - p_held).norm();
  if (step > limits_.max_target_step_m) {
    return "target " + Metres(step) + " from the task's current one, beyond max_target_step_m " +
           Metres(limits_.max_target_step_m) + " (references in the stack file)";
  }
  for (const Anchor& anchor : it->second.anchors) {
    if (anchor.contact != nullptr && !anchor.contact->config().active) continue;
    // A base link's target is in its own frame, a world task's in the world.
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    if (anchor.contact != nullptr) origin = robot_.FramePose(anchor.frame).translation();
    const double distance = (p_goal - origin).norm();
    const double bound = anchor.reach + limits_.workspace_margin_m;
    if (distance > bound) {
      return "target " + Metres(distance) + " from " + robot_.frame_names()[anchor.frame] +
             ", beyond the chain's reach " + Metres(anchor.reach) + " plus workspace_margin_m " +
             Metres(limits_.workspace_margin_m);
    }
  }
  return "";
}

std::string ReferencePolicy::CheckGains(const std::string& task, double lambda, double weight) const {
  if (lambda < limits_.lambda_min || lambda > limits_.lambda_max) {
    std::ostringstream out;
    out << "lambda " << lambda << " outside [" << limits_.lambda_min << ", " << limits_.lambda_max
        << "] (references.lambda in the stack file)";
    return out.str();
  }
  const double file_weight = file_weights_.at(task);
  if (weight > file_weight * limits_.weight_ratio || weight < file_weight / limits_.weight_ratio) {
    std::ostringstream out;
    out << "weight " << weight << " more than weight_ratio " << limits_.weight_ratio
        << " away from the stack file's " << file_weight;
    return out.str();
  }
  return "";
}

std::string ReferencePolicy::CheckTorqueLimit(const std::string& joint_or_group, double tau_nm) const {
  const model::RobotDescription& d = robot_.description();
  const auto group = d.groups.find(joint_or_group);
  const std::vector<std::string> joints =
      group != d.groups.end() ? group->second : std::vector<std::string>{joint_or_group};
  for (const std::string& joint : joints) {
    const model::ActuatedJoint* j = FindJoint(d, joint);
    if (j == nullptr) continue;
    const double max_nm = limits_.max_torque_limit_factor * j->limits.effort;
    if (tau_nm < limits_.min_torque_limit_nm || tau_nm > max_nm) {
      std::ostringstream out;
      out << "torque limit " << tau_nm << " N m of " << joint << " outside [" << limits_.min_torque_limit_nm
          << ", " << max_nm << "] (min_torque_limit_nm, max_torque_limit_factor times the joint's effort)";
      return out.str();
    }
  }
  return "";
}

std::string ReferencePolicy::CheckPostureTarget(const std::string& joint, double q_rad) const {
  const model::ActuatedJoint* j = FindJoint(robot_.description(), joint);
  if (j == nullptr) return "";
  if (q_rad < j->limits.lower || q_rad > j->limits.upper) {
    std::ostringstream out;
    out << "posture target " << q_rad << " rad of " << joint << " outside its limits [" << j->limits.lower
        << ", " << j->limits.upper << "]";
    return out.str();
  }
  return "";
}

std::string ReferencePolicy::CheckActivation(const std::string& name, bool active) const {
  if (active) return "";
  const auto type = stack_.types.find(name);
  if (type == stack_.types.end() || (type->second != "Contact" && type->second != "TorqueLimits")) return "";
  const auto& allowed = limits_.may_deactivate;
  if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) return "";
  return "'" + name + "' is a " + type->second +
         (type->second == "Contact" ? " task" : " constraint") +
         "; switching it off needs the stack file's references.may_deactivate to name it";
}

}  // namespace wbc::daemon
