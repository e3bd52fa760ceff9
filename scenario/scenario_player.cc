#include "scenario/scenario_player.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace wbc::scenario {
namespace {

// Ticks land on the simulator's integer-microsecond clock; a step due at t
// completes at the first tick with time >= t - kTimeEps.
constexpr double kTimeEps = 1e-7;

wbc::task_reference_t Blank(const std::string& task, int8_t kind) {
  wbc::task_reference_t m{};
  m.utime = 0;
  m.task = task;
  m.kind = kind;
  for (double& p : m.position) p = 0.0;
  m.orientation[0] = 1.0;
  m.orientation[1] = m.orientation[2] = m.orientation[3] = 0.0;
  m.duration_s = 0.0;
  m.profile = wbc::task_reference_t::PROFILE_LINEAR;
  m.num_joints = 0;
  m.active = false;
  m.lambda = 0.0;
  m.weight = 0.0;
  return m;
}

}  // namespace

ScenarioPlayer::ScenarioPlayer(std::vector<TrackedTask> tasks, std::vector<Step> steps)
    : tasks_(std::move(tasks)), steps_(std::move(steps)), refs_(tasks_.size()) {}

int ScenarioPlayer::TaskIndex(const std::string& name) const {
  for (std::size_t i = 0; i < tasks_.size(); ++i)
    if (tasks_[i].task == name) return static_cast<int>(i);
  return -1;
}

Eigen::Vector3d ScenarioPlayer::ReferencePosition(int task, double t_s) const {
  const TaskReference& r = refs_.at(static_cast<std::size_t>(task));
  if (!r.valid) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (r.duration_s <= 0.0) return r.target;
  const double s = lcmtypes::SampleProfile(r.profile, (t_s - r.t0_s) / r.duration_s).s;
  return r.start + s * (r.target - r.start);
}

Eigen::Quaterniond ScenarioPlayer::ReferenceOrientation(int task, double t_s) const {
  const TaskReference& r = refs_.at(static_cast<std::size_t>(task));
  if (!r.valid) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return Eigen::Quaterniond(nan, nan, nan, nan);
  }
  if (r.duration_s <= 0.0) return r.orientation;
  const double s = lcmtypes::SampleProfile(r.profile, (t_s - r.t0_s) / r.duration_s).s;
  return r.start_orientation.slerp(s, r.orientation);
}

void ScenarioPlayer::SetTarget(int task, const Observation& obs, const Eigen::Vector3d* absolute,
                               const Eigen::Vector3d* offset, const Step& step,
                               double duration_s, std::vector<wbc::task_reference_t>* out,
                               int8_t kind) {
  TaskReference& r = refs_[static_cast<std::size_t>(task)];
  const Eigen::Isometry3d& measured = obs.task_pose[static_cast<std::size_t>(task)];
  // The daemon's hand-over: this tick is the first at or after the end of
  // the task's latest move.
  const double end_s = r.t0_s + r.duration_s;
  const bool handover = r.valid && kind == wbc::task_reference_t::KIND_TRAJECTORY &&
                        r.duration_s > 0.0 && duration_s > 0.0 &&
                        end_s <= obs.t_s + kTimeEps && end_s > previous_t_s_ + kTimeEps;
  const Eigen::Vector3d current = handover  ? r.target
                                  : r.valid ? ReferencePosition(task, obs.t_s)
                                            : measured.translation();
  Eigen::Quaterniond current_orientation = handover  ? r.orientation
                                           : r.valid ? ReferenceOrientation(task, obs.t_s)
                                                     : Eigen::Quaterniond(measured.linear());
  current_orientation.normalize();
  Eigen::Quaterniond orientation = current_orientation;
  if (step.has_orientation)
    orientation = Eigen::Quaterniond(step.orientation[0], step.orientation[1],
                                     step.orientation[2], step.orientation[3]);
  orientation.normalize();
  r.valid = true;
  r.target = absolute ? *absolute : current + *offset;
  // A pose is set at once (duration 0); a trajectory starts where the
  // reference is now (at a hand-over: where the previous move ended).
  r.start = kind == wbc::task_reference_t::KIND_POSE ? r.target : current;
  r.start_orientation = kind == wbc::task_reference_t::KIND_POSE ? orientation : current_orientation;
  r.orientation = orientation;
  r.t0_s = handover ? end_s : obs.t_s;
  r.duration_s = duration_s;
  r.profile = step.profile;
  wbc::task_reference_t m = Blank(tasks_[static_cast<std::size_t>(task)].task, kind);
  for (int i = 0; i < 3; ++i) m.position[i] = r.target[i];
  m.orientation[0] = orientation.w();
  m.orientation[1] = orientation.x();
  m.orientation[2] = orientation.y();
  m.orientation[3] = orientation.z();
  m.duration_s = duration_s;
  m.profile = lcmtypes::ProfileToMessage(step.profile);
  out->push_back(m);
}

void ScenarioPlayer::Start(const Step& step, const Observation& obs,
                           std::vector<wbc::task_reference_t>* out) {
  using Ref = wbc::task_reference_t;
  switch (step.kind) {
    case StepKind::kWait:
    case StepKind::kSettle:
      break;
    case StepKind::kMove: {
      const Eigen::Vector3d offset(step.offset[0], step.offset[1], step.offset[2]);
      for (const auto& name : step.tasks)
        SetTarget(TaskIndex(name), obs, nullptr, &offset, step, step.duration_s, out,
                  Ref::KIND_TRAJECTORY);
      break;
    }
    case StepKind::kMoveTo:
    case StepKind::kSetPose: {
      const Eigen::Vector3d p(step.position[0], step.position[1], step.position[2]);
      const bool pose = step.kind == StepKind::kSetPose;
      SetTarget(TaskIndex(step.tasks.at(0)), obs, &p, nullptr, step, pose ? 0.0 : step.duration_s,
                out, pose ? Ref::KIND_POSE : Ref::KIND_TRAJECTORY);
      break;
    }
    case StepKind::kActivate: {
      Ref m = Blank(step.tasks.at(0), Ref::KIND_ACTIVATION);
      m.active = step.active;
      out->push_back(m);
      break;
    }
    case StepKind::kTorqueLimit:
    case StepKind::kPosture: {
      Ref m = Blank(step.tasks.at(0),
                    step.kind == StepKind::kPosture ? Ref::KIND_POSTURE : Ref::KIND_TORQUE_LIMIT);
      m.num_joints = static_cast<int32_t>(step.joints.size());
      m.joint_name = step.joints;
      m.value.resize(step.joints.size());
      for (std::size_t j = 0; j < step.joints.size(); ++j)
        m.value[j] = step.values.size() == step.joints.size() ? step.values[j] : step.values.at(0);
      out->push_back(m);
      break;
    }
    case StepKind::kGains: {
      Ref m = Blank(step.tasks.at(0), Ref::KIND_GAINS);
      m.lambda = step.lambda;
      m.weight = step.weight;
      out->push_back(m);
      break;
    }
  }
}

bool ScenarioPlayer::Settled(const Step& step, const Observation& obs) {
  const double elapsed = obs.t_s - step_t0_s_;
  const bool base = obs.base_speed > obs.max_joint_speed;
  speeds_.push_back({obs.t_s, base ? obs.base_speed : obs.max_joint_speed,
                     base ? "the base" : obs.fastest_joint, base});
  while (speeds_.front().t_s < obs.t_s - step.window_s - kTimeEps) speeds_.pop_front();
  const bool still = obs.max_joint_speed < step.speed_tol && obs.base_speed < step.speed_tol;
  if (!still || elapsed < step.min_s - kTimeEps) {
    still_since_s_ = std::numeric_limits<double>::quiet_NaN();
  } else if (std::isnan(still_since_s_)) {
    still_since_s_ = obs.t_s;
  }
  if (!std::isnan(still_since_s_) && obs.t_s - still_since_s_ >= step.window_s - kTimeEps)
    return true;
  if (elapsed < step.duration_s - kTimeEps) return false;
  const Speed* top = &speeds_.front();
  for (const Speed& s : speeds_)
    if (s.speed > top->speed) top = &s;
  char line[320];
  std::snprintf(line, sizeof(line),
                "%s (settle): did not settle within max_s = %g s: the largest speed over the last "
                "%g s was %.4g %s at %s (speed_tol %g)",
                step.key.empty() ? "a step" : step.key.c_str(), step.duration_s, step.window_s,
                top->speed, top->base ? "m/s" : "rad/s",
                top->where.empty() ? "a joint" : top->where.c_str(), step.speed_tol);
  abort_reason_ = line;
  return false;
}

bool ScenarioPlayer::Completed(const Step& step, const Observation& obs) {
  const double elapsed = obs.t_s - step_t0_s_;
  switch (step.kind) {
    case StepKind::kWait:
      return elapsed >= step.duration_s - kTimeEps;
    case StepKind::kSettle:
      return Settled(step, obs);
    case StepKind::kMove:
    case StepKind::kMoveTo:
      return !step.wait || elapsed >= step.duration_s - kTimeEps;
    default:
      return true;
  }
}

bool ScenarioPlayer::Advance(const Observation& obs, std::vector<wbc::task_reference_t>* out) {
  if (obs.task_pose.size() != tasks_.size())
    throw std::invalid_argument("ScenarioPlayer::Advance: " + std::to_string(obs.task_pose.size()) +
                                " task poses for " + std::to_string(tasks_.size()) +
                                " tracked tasks");
  while (!done() && !aborted()) {
    const Step& step = steps_[static_cast<std::size_t>(next_)];
    if (!started_) {
      started_ = true;
      step_t0_s_ = obs.t_s;
      still_since_s_ = std::numeric_limits<double>::quiet_NaN();
      speeds_.clear();
      if (!step.mark.empty()) marks_[step.mark] = obs.t_s;
      Start(step, obs, out);
    }
    if (!Completed(step, obs)) break;
    if (!step.mark.empty()) marks_[step.mark + ".end"] = obs.t_s;
    started_ = false;
    ++next_;
  }
  previous_t_s_ = obs.t_s;
  return done() && !aborted();
}

}  // namespace wbc::scenario
