#include "ctl/reference_message.h"

#include <algorithm>

#include "model/command_line.h"

namespace wbc::ctl {
namespace {

using R = wbc::task_reference_t;

void SetPose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, R* r) {
  for (int i = 0; i < 3; ++i) r->position[i] = p[i];
  r->orientation[0] = q.w();
  r->orientation[1] = q.x();
  r->orientation[2] = q.y();
  r->orientation[3] = q.z();
}

void SetJoints(const std::vector<NamedValue>& values, R* r) {
  r->num_joints = static_cast<int32_t>(values.size());
  for (const NamedValue& v : values) {
    r->joint_name.push_back(v.name);
    r->value.push_back(v.value);
  }
}

}  // namespace

std::optional<TaskFrames> CartesianFrames(const scenario::StackNames& stack,
                                          const std::string& task) {
  if (!stack.HasTask(task) || stack.Type(task) != "Cartesian") return std::nullopt;
  const auto distal = stack.distal_link.find(task);
  if (distal == stack.distal_link.end()) return std::nullopt;
  const auto base = stack.base_link.find(task);
  return TaskFrames{distal->second, base == stack.base_link.end() ? "world" : base->second};
}

bool NeedsMeasuredPose(const Command& command) {
  return command.kind == CommandKind::kMove ||
         (command.kind == CommandKind::kPose && !command.has_orientation);
}

std::string TorqueLimitConstraint(const Command& command, const scenario::StackNames& stack) {
  if (!command.target.empty()) return command.target;
  const std::vector<std::string> found = stack.ConstraintsOfType("TorqueLimits");
  if (found.size() == 1) return found.front();
  std::string names;
  for (const auto& n : found) names += " " + n;
  throw model::UsageError("limit: name the constraint: " + stack.file + " has " +
                          std::to_string(found.size()) + " TorqueLimits constraints" +
                          (found.empty() ? "" : " (" + names.substr(1) + ")"));
}

std::vector<NamedValue> ExpandGroups(const std::vector<NamedValue>& values,
                                     const JointGroups& groups) {
  std::vector<NamedValue> out;
  for (const NamedValue& v : values) {
    const auto group = groups.find(v.name);
    if (group == groups.end()) {
      out.push_back(v);
      continue;
    }
    for (const std::string& joint : group->second) out.push_back({joint, v.value});
  }
  return out;
}

wbc::task_reference_t BuildReference(const Command& command, const ReferenceInputs& inputs) {
  R r{};
  r.utime = inputs.utime;
  r.task = command.target;
  r.orientation[0] = 1.0;
  r.num_joints = 0;
  r.profile = R::PROFILE_LINEAR;
  const Eigen::Vector3d xyz(command.xyz[0], command.xyz[1], command.xyz[2]);
  switch (command.kind) {
    case CommandKind::kMove:
    case CommandKind::kPose: {
      r.kind = command.kind == CommandKind::kMove ? R::KIND_TRAJECTORY : R::KIND_POSE;
      if (command.kind == CommandKind::kMove) {
        r.duration_s = command.duration_s;
        r.profile = command.profile;
      }
      if (command.kind == CommandKind::kPose && command.has_orientation) {
        SetPose(xyz, Eigen::Quaterniond(command.wxyz[0], command.wxyz[1], command.wxyz[2],
                                        command.wxyz[3]),
                &r);
      } else if (inputs.measured_pose != nullptr) {
        const Eigen::Isometry3d& X = *inputs.measured_pose;
        const Eigen::Vector3d p = command.kind == CommandKind::kMove ? Eigen::Vector3d(X.translation() + xyz) : xyz;
        SetPose(p, Eigen::Quaterniond(X.linear()).normalized(), &r);
      } else {
        // Refused by wbcd whatever the task (reference_message.h).
        for (double& q : r.orientation) q = 0.0;
      }
      break;
    }
    case CommandKind::kPosture:
      r.kind = R::KIND_POSTURE;
      SetJoints(command.values, &r);
      break;
    case CommandKind::kActivate:
      r.kind = R::KIND_ACTIVATION;
      r.active = command.active;
      break;
    case CommandKind::kLimit:
      r.kind = R::KIND_TORQUE_LIMIT;
      r.task = inputs.constraint;
      SetJoints(inputs.groups ? ExpandGroups(command.values, *inputs.groups) : command.values, &r);
      break;
    case CommandKind::kGains:
      r.kind = R::KIND_GAINS;
      r.lambda = command.lambda;
      r.weight = command.weight;
      break;
    case CommandKind::kEstop:
    case CommandKind::kReset:
    case CommandKind::kStatus:
      break;
  }
  return r;
}

std::optional<Answer> FindAnswer(const wbc::controller_status_t& status, int64_t utime,
                                 const std::string& task) {
  const std::size_t n = std::min<std::size_t>(
      {static_cast<std::size_t>(std::max(status.num_references, 0)), status.reference_utime.size(),
       status.reference_task.size(), status.reference_accepted.size(),
       status.reference_error.size()});
  for (std::size_t i = 0; i < n; ++i) {
    if (status.reference_utime[i] != utime || status.reference_task[i] != task) continue;
    return Answer{status.reference_accepted[i] != 0, status.reference_error[i]};
  }
  return std::nullopt;
}

}  // namespace wbc::ctl
