#include "daemon/controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "controllers/tasks/cartesian_task.h"
#include "controllers/tasks/com_task.h"
#include "controllers/tasks/contact_task.h"
#include "controllers/tasks/postural_task.h"

namespace wbc::daemon {
namespace {

int8_t ToLcmStatus(controllers::SolverStatus status) {
  using S = wbc::controller_status_t;
  switch (status) {
    case controllers::SolverStatus::kSolved: return S::STATUS_SOLVED;
    case controllers::SolverStatus::kInfeasible: return S::STATUS_INFEASIBLE;
    case controllers::SolverStatus::kMaxIterations: return S::STATUS_MAX_ITER;
    case controllers::SolverStatus::kNumericalError: return S::STATUS_ERROR;
  }
  return S::STATUS_ERROR;
}

bool UsableSolution(controllers::StackStatus status) {
  return status == controllers::StackStatus::kSolved ||
         status == controllers::StackStatus::kRelaxed;
}

// A torque row binds when its predicted torque is this close to its bound.
constexpr double kBindingTolerance_Nm = 1e-4;
// A constraint's row or bound binds when this close, relative to max(1, |bound|).
constexpr double kBindingTolerance = 1e-6;

int8_t ToLcmRow(controllers::TorqueRowState state) {
  using S = wbc::controller_status_t;
  switch (state) {
    case controllers::TorqueRowState::kFree: return S::TORQUE_ROW_FREE;
    case controllers::TorqueRowState::kLower: return S::TORQUE_ROW_LOWER;
    case controllers::TorqueRowState::kUpper: return S::TORQUE_ROW_UPPER;
    case controllers::TorqueRowState::kStatic: return S::TORQUE_ROW_STATIC;
    case controllers::TorqueRowState::kRelaxed: return S::TORQUE_ROW_RELAXED;
  }
  return S::TORQUE_ROW_FREE;
}

bool AtBound(double value, double bound) {
  return std::isfinite(bound) && std::abs(value - bound) <= kBindingTolerance * std::max(1.0, std::abs(bound));
}

// Rows and bounds of `c` at a bound in x. No allocation.
int CountBinding(const controllers::Constraint& c, const Eigen::VectorXd& x) {
  int count = 0;
  for (Eigen::Index i = 0; i < c.C().rows(); ++i) {
    const double y = c.C().row(i).dot(x);
    count += AtBound(y, c.l()[i]) || AtBound(y, c.u()[i]);
  }
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    count += AtBound(x[i], c.lb()[i]) || AtBound(x[i], c.ub()[i]);
  }
  return count;
}

// Norm of the error of the rows the task controls (its indices), 0 when off.
double ControlledError(const controllers::Task& task) {
  if (!task.config().active) return 0.0;
  if (task.config().indices.empty()) return task.error().norm();
  double sum = 0.0;
  for (const int i : task.config().indices) sum += task.error()[i] * task.error()[i];
  return std::sqrt(sum);
}

// One line on the first joint with a torque fault, into `fault` (its
// capacity reserved: no allocation).
void AppendTorqueFault(const std::string& joint, int8_t fault, double predicted, double measured,
                       double lo, double hi, std::string& out) {
  char line[200];
  if (fault & wbc::controller_status_t::TORQUE_FAULT_PREDICTED) {
    std::snprintf(line, sizeof(line), "torque: %s predicted %.2f N m outside its limits [%.2f, %.2f]",
                  joint.c_str(), predicted, lo, hi);
  } else {
    std::snprintf(line, sizeof(line), "torque: %s measured %.2f N m outside its limits [%.2f, %.2f]",
                  joint.c_str(), measured, lo, hi);
  }
  out.assign(line);
}

}  // namespace

Controller::Controller(std::unique_ptr<model::RobotModel> robot, controllers::LoadedStack stack)
    : robot_(std::move(robot)),
      stack_(std::move(stack)),
      torque_limits_(stack_.torque_limits),
      reference_policy_(*robot_, stack_) {
  controllers::Measurements& m = measurements_;
  m.q = Eigen::VectorXd::Zero(robot_->nq());
  m.v = Eigen::VectorXd::Zero(robot_->nv());
  m.tau = Eigen::VectorXd::Zero(robot_->num_joints());
  m.q_ref = Eigen::VectorXd::Zero(robot_->num_joints());
  m.qd_ref = Eigen::VectorXd::Zero(robot_->num_joints());
  if (torque_limits_ != nullptr) m.wrench_frames = torque_limits_->contact_frames();
  m.wrenches.assign(m.wrench_frames.size(), model::Vector6d::Zero());
  m.wrench_measured.assign(m.wrench_frames.size(), 0);
  q_d_ = Eigen::VectorXd::Zero(robot_->nq());
  q_model_ = q_d_;
  x_ = Eigen::VectorXd::Zero(robot_->nv());
  v_d_ = Eigen::VectorXd::Zero(robot_->nv());
  q_ref_ = Eigen::VectorXd::Zero(robot_->num_joints());
  tau_predicted_ = Eigen::VectorXd::Zero(robot_->num_joints());
  row_states_.resize(robot_->num_joints());
  motions_.reserve(16);
}

Controller::~Controller() = default;

void Controller::SizeMessages(wbc::joint_command_t& command,
                              wbc::controller_status_t& status) const {
  // Generated LCM types leave their scalars uninitialised: size by the
  // vectors, and start the counters when sizing.
  const int n = robot_->num_joints();
  if (static_cast<int>(command.q_ref.size()) != n || command.num_joints != n) {
    command = wbc::joint_command_t{};
    command.num_joints = n;
    command.joint_name = robot_->joint_names();
    command.q_ref.assign(n, 0.0);
    command.qd_ref.assign(n, 0.0);
    command.tau_ff.assign(n, 0.0);
    command.kp.assign(stack_.servo.kp.data(), stack_.servo.kp.data() + n);
    command.kd.assign(stack_.servo.kd.data(), stack_.servo.kd.data() + n);
  }
  const int levels = stack_.stack->num_levels();
  if (static_cast<int>(status.level_status.size()) != levels || status.num_levels != levels ||
      static_cast<int>(status.tau_predicted.size()) != n || status.num_joints != n) {
    status = wbc::controller_status_t{};
    status.num_levels = levels;
    status.level_time_us.assign(levels, 0.0);
    status.level_status.assign(levels, 0);
    status.level_iterations.assign(levels, 0);
    status.num_joints = n;
    status.joint_name = robot_->joint_names();
    status.tau_predicted.assign(n, 0.0);
    status.tau_limit_min.assign(n, 0.0);
    status.tau_limit_max.assign(n, 0.0);
    status.tau_min.assign(n, 0.0);
    status.tau_max.assign(n, 0.0);
    status.torque_row.assign(n, wbc::controller_status_t::TORQUE_ROW_OFF);
    status.torque_fault.assign(n, 0);
    status.constraint_name = stack_.constraint_names;
    status.num_constraints = static_cast<int32_t>(status.constraint_name.size());
    status.constraint_enabled.assign(status.num_constraints, false);
    status.constraint_binding.assign(status.num_constraints, 0);
    status.task_name.clear();
    for (const auto& level : stack_.stack->levels()) {
      for (const auto& task : level) status.task_name.push_back(task->name());
    }
    status.num_tasks = static_cast<int>(status.task_name.size());
    status.task_error.assign(status.num_tasks, 0.0);
    status.fault.reserve(256);
  }
}

void Controller::Tick(const MeasuredState& state, wbc::joint_command_t& command,
                      wbc::controller_status_t& status) {
  const auto start = std::chrono::steady_clock::now();
  SizeMessages(command, status);
  const double dt = stack_.context.dt_s;
  const double t = state.utime * 1e-6;
  if (!synchronised_) {
    q_d_ = state.q;
    synchronised_ = true;
  }
  // Open loop: the model at the last command's state (q_d, v_d).
  q_model_ = q_d_;
  robot_->Update(q_model_, v_d_);
  const bool wrenches_complete = ReadMeasurements(state, t);
  AdvanceTrajectories(t);

  const controllers::StackResult& result = stack_.stack->Solve(*robot_, stack_.context);
  const bool usable =
      wrenches_complete && UsableSolution(result.status) && result.x.allFinite();

  command.utime = state.utime;
  command.seq += 1;
  command.state_seq = state.seq;
  command.sender = sender_;
  status.sender = sender_;
  if (usable) {
    x_ = result.x;
    PredictTorques();
    // Velocity level: v_d = qd*; acceleration level: v_d = v + qdd dT (the
    // semi-implicit Euler step the torque prediction assumes). Then
    // q_d <- q (+) v_d dT, from the model's configuration.
    if (stack_.context.level == controllers::ControlLevel::kAcceleration) {
      v_d_ = robot_->v() + dt * x_;
    } else {
      v_d_ = x_;
    }
    robot_->Integrate(q_model_, v_d_, dt, q_d_);
    for (int j = 0; j < robot_->num_joints(); ++j) {
      const auto& limits = robot_->description().joints[j].limits;
      const double q = std::clamp(q_d_[robot_->qpos_address(j)], limits.lower, limits.upper);
      command.q_ref[j] = q;
      command.qd_ref[j] = v_d_[robot_->dof_address(j)];
      command.tau_ff[j] = 0.0;
      q_ref_[j] = q;
    }
    has_reference_ = true;
    command.mode = wbc::joint_command_t::MODE_TRACK;
  } else {
    // Hold the last reference; q_d stays there too, so the next good tick
    // continues from it instead of jumping.
    FillHold(state, command);
    v_d_.setZero();
  }
  NoteSentReference(command);

  status.utime = state.utime;
  status.seq = command.seq;
  status.state_seq = state.seq;
  status.mode = command.mode;
  status.fault.clear();
  if (!wrenches_complete) {
    status.fault = "state lacks a force/torque reading the torque limits need: holding";
  } else if (!usable) {
    status.fault = std::string("stack ") + controllers::ToString(result.status) + ": holding";
  }
  FillStatus(state, result, status);
  status.trajectory_rate = trajectory_rate_;
  UpdateGovernor(status);
  status.tick_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
}

void Controller::AdvanceTrajectories(double t_s) {
  // A gap in the state stream does not run the trajectories ahead.
  const double max_step_s = 10.0 * stack_.context.dt_s;
  if (!has_clock_) {
    trajectory_time_s_ = t_s;
    has_clock_ = true;
  } else {
    trajectory_time_s_ += trajectory_rate_ * std::clamp(t_s - last_tick_s_, 0.0, max_step_s);
  }
  last_tick_s_ = t_s;
  const double r = trajectory_rate_;
  for (Motion& motion : motions_) {
    TrajectorySequence::Target target;
    if (!motion.sequence.Sample(trajectory_time_s_, &target)) continue;
    motion.task->SetTarget(target.X, r * target.twist);
    // Read at acceleration level only (the velocity level has no a_ff).
    motion.task->SetTargetAcceleration(r * r * target.acceleration);
  }
}

void Controller::StartOver() {
  synchronised_ = false;
  for (const auto& [name, task] : stack_.tasks) {
    if (auto* cartesian = dynamic_cast<controllers::CartesianTask*>(task)) cartesian->ClearTarget();
    if (auto* contact = dynamic_cast<controllers::ContactTask*>(task)) contact->ResetReference();
    if (auto* com = dynamic_cast<controllers::ComTask*>(task)) com->ClearTarget();
  }
  motions_.clear();
  has_clock_ = false;
  trajectory_rate_ = 1.0;
  has_reference_ = false;
}

void Controller::UpdateGovernor(const wbc::controller_status_t& status) {
  const controllers::TrajectoryGovernor& g = stack_.governor;
  if (!g.enabled) return;
  bool binding = false;
  for (const int8_t row : status.torque_row) {
    binding = binding || row == wbc::controller_status_t::TORQUE_ROW_LOWER ||
              row == wbc::controller_status_t::TORQUE_ROW_UPPER;
  }
  const double dt = stack_.context.dt_s;
  trajectory_rate_ = binding ? std::max(0.0, trajectory_rate_ - dt / g.slow_down_s)
                             : std::min(1.0, trajectory_rate_ + dt / g.speed_up_s);
}

void Controller::PredictTorques() {
  if (torque_limits_ != nullptr) torque_limits_->PredictedTorques(x_, tau_predicted_);
}

void Controller::FillStatus(const MeasuredState& state, const controllers::StackResult& result,
                            wbc::controller_status_t& status) {
  for (int k = 0; k < status.num_levels && k < static_cast<int>(result.levels.size()); ++k) {
    status.level_time_us[k] = result.levels[k].time_us;
    status.level_status[k] = ToLcmStatus(result.levels[k].status);
    status.level_iterations[k] = result.levels[k].iterations;
  }
  status.relaxed = result.status == controllers::StackStatus::kRelaxed;
  if (status.relaxed) {
    for (int8_t& s : status.level_status) {
      if (s == wbc::controller_status_t::STATUS_SOLVED) s = wbc::controller_status_t::STATUS_RELAXED;
    }
  }
  if (torque_limits_ != nullptr) FillTorqueStatus(state, status);
  if (status.relaxed && status.fault.empty()) {
    status.fault = kRelaxedFault;
    // Appended in place: the fault's capacity is reserved (no allocation).
    for (const auto& name : result.relaxed_constraints) status.fault.append(" ").append(name);
  }
  FillConstraintStatus(result, status);
  int i = 0;
  for (const auto& level : stack_.stack->levels()) {
    for (const auto& task : level) status.task_error[i++] = ControlledError(*task);
  }
}

void Controller::FillTorqueStatus(const MeasuredState& state, wbc::controller_status_t& status) {
  using S = wbc::controller_status_t;
  const controllers::TorqueLimits& limits = *torque_limits_;
  const bool active = limits.active();
  if (active) limits.RowStates(x_, kBindingTolerance_Nm, row_states_);
  const double tolerance = limits.config().measured_tolerance_Nm;
  int faults = 0;
  for (int j = 0; j < status.num_joints; ++j) {
    const double lo = limits.tau_min()[j], hi = limits.tau_max()[j];
    status.tau_predicted[j] = tau_predicted_[j];
    status.tau_limit_min[j] = lo;
    status.tau_limit_max[j] = hi;
    status.tau_min[j] = active ? limits.bound_min()[j] : lo;
    status.tau_max[j] = active ? limits.bound_max()[j] : hi;
    status.torque_row[j] = active ? ToLcmRow(row_states_[j]) : S::TORQUE_ROW_OFF;
    int8_t fault = 0;
    // A hold command does not follow the prediction: only a tracking one is judged.
    if (status.mode == wbc::joint_command_t::MODE_TRACK &&
        (tau_predicted_[j] > hi + kBindingTolerance_Nm || tau_predicted_[j] < lo - kBindingTolerance_Nm)) {
      fault |= S::TORQUE_FAULT_PREDICTED;
    }
    if (state.tau[j] > hi + tolerance || state.tau[j] < lo - tolerance) fault |= S::TORQUE_FAULT_MEASURED;
    status.torque_fault[j] = fault;
    if (fault != 0 && faults++ == 0 && status.fault.empty()) {
      AppendTorqueFault(status.joint_name[j], fault, tau_predicted_[j], state.tau[j], lo, hi,
                        status.fault);
    }
  }
  if (!status.fault.empty() || !active) return;
  for (int j = 0; j < status.num_joints; ++j) {
    if (row_states_[j] != controllers::TorqueRowState::kRelaxed) continue;
    char line[200];
    std::snprintf(line, sizeof(line),
                  "torque: %s cannot hold its posture within [%.2f, %.2f] N m (static %.2f): row relaxed",
                  status.joint_name[j].c_str(), limits.tau_min()[j] * limits.sigma(),
                  limits.tau_max()[j] * limits.sigma(), limits.static_torque()[j]);
    status.fault.assign(line);
    return;
  }
}

void Controller::FillConstraintStatus(const controllers::StackResult& result,
                                      wbc::controller_status_t& status) const {
  const auto& constraints = stack_.stack->constraints();
  for (int k = 0; k < status.num_constraints && k < static_cast<int>(constraints.size()); ++k) {
    const controllers::Constraint& c = *constraints[k];
    status.constraint_enabled[k] = c.active();
    status.constraint_binding[k] = c.active() ? CountBinding(c, result.x) : 0;
  }
}

bool Controller::ReadMeasurements(const MeasuredState& state, double t_s) {
  controllers::Measurements& m = measurements_;
  m.q = state.q;
  m.v = state.v;
  m.tau = state.tau;
  m.t_s = t_s;
  m.has_joint_state = true;
  std::fill(m.wrench_measured.begin(), m.wrench_measured.end(), 0);
  wrench_slot_.resize(state.wrenches.size(), -1);
  for (std::size_t i = 0; i < state.wrenches.size(); ++i) {
    const MeasuredWrench& w = state.wrenches[i];
    int& slot = wrench_slot_[i];
    // The state's wrench order is found once and checked every tick.
    if (slot < 0 || m.wrench_frames[slot] != w.frame) {
      const auto it = std::find(m.wrench_frames.begin(), m.wrench_frames.end(), w.frame);
      slot = it == m.wrench_frames.end() ? -1 : static_cast<int>(it - m.wrench_frames.begin());
      if (slot < 0) continue;
    }
    m.wrenches[slot] << w.force_S, w.torque_S;
    m.wrench_measured[slot] = 1;
  }
  stack_.context.measured = &measurements_;
  return std::all_of(m.wrench_measured.begin(), m.wrench_measured.end(),
                     [](char measured) { return measured != 0; });
}

void Controller::NoteSentReference(const wbc::joint_command_t& command) {
  const int n = robot_->num_joints();
  measurements_.q_ref = Eigen::Map<const Eigen::VectorXd>(command.q_ref.data(), n);
  measurements_.qd_ref = Eigen::Map<const Eigen::VectorXd>(command.qd_ref.data(), n);
  measurements_.has_sent_reference = true;
}

void Controller::FillHold(const MeasuredState& state, wbc::joint_command_t& command) const {
  for (int j = 0; j < robot_->num_joints(); ++j) {
    command.q_ref[j] = has_reference_ ? q_ref_[j] : state.q[robot_->qpos_address(j)];
    command.qd_ref[j] = 0.0;
    command.tau_ff[j] = 0.0;
  }
  command.mode = wbc::joint_command_t::MODE_HOLD;
}

std::string Controller::ApplyReference(const wbc::task_reference_t& reference, double now_s) {
  using R = wbc::task_reference_t;
  controllers::Task* task = stack_.stack->FindTask(reference.task);
  controllers::Constraint* constraint = stack_.stack->FindConstraint(reference.task);
  if (task == nullptr && constraint == nullptr) {
    return "no task or constraint named '" + reference.task + "'";
  }
  switch (reference.kind) {
    case R::KIND_POSE:
    case R::KIND_TRAJECTORY: {
      auto* cartesian = dynamic_cast<controllers::CartesianTask*>(task);
      if (cartesian == nullptr) return "not a Cartesian task";
      const Eigen::Map<const Eigen::Vector3d> p(reference.position);
      const Eigen::Map<const Eigen::Vector4d> wxyz(reference.orientation);
      if (!p.allFinite() || !wxyz.allFinite() || wxyz.norm() < 0.5) {
        return "position must be finite and orientation a unit quaternion (w x y z)";
      }
      if (!std::isfinite(reference.duration_s) || reference.duration_s < 0) {
        return "duration_s must be finite and >= 0";
      }
      TrajectoryProfile profile = TrajectoryProfile::kLinear;
      if (reference.kind == R::KIND_TRAJECTORY &&
          !lcmtypes::ProfileFromMessage(reference.profile, &profile)) {
        return "unknown profile " + std::to_string(reference.profile) +
               "; profiles are PROFILE_LINEAR (0) and PROFILE_MINIMUM_JERK (1)";
      }
      const std::string out_of_bounds = reference_policy_.CheckTarget(*cartesian, p, synchronised_);
      if (!out_of_bounds.empty()) return out_of_bounds;
      Eigen::Isometry3d X_goal = Eigen::Isometry3d::Identity();
      X_goal.translation() = p;
      X_goal.linear() = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized().toRotationMatrix();
      const Eigen::Isometry3d X_held = cartesian->has_target() ? cartesian->target() : cartesian->pose();
      const double duration = reference.kind == R::KIND_POSE ? 0.0 : reference.duration_s;
      Motion* motion = nullptr;
      for (Motion& m : motions_) {
        if (m.task == cartesian) motion = &m;
      }
      if (motion == nullptr) {
        motions_.push_back({cartesian, TrajectorySequence()});
        motion = &motions_.back();
      }
      const double start_s = has_clock_ ? trajectory_time_s_ : now_s;
      motion->sequence.Start(X_goal, duration, profile, start_s, stack_.context.dt_s, X_held);
      return "";
    }
    case R::KIND_POSTURE: {
      auto* postural = dynamic_cast<controllers::PosturalTask*>(task);
      if (postural == nullptr) return "not a postural task";
      for (int k = 0; k < reference.num_joints; ++k) {
        if (!std::isfinite(reference.value[k])) return "non-finite joint target";
        const std::string outside = reference_policy_.CheckPostureTarget(reference.joint_name[k], reference.value[k]);
        if (!outside.empty()) return outside;
        try {
          postural->SetJointTarget(*robot_, reference.joint_name[k], reference.value[k]);
        } catch (const std::exception& e) {
          return e.what();
        }
      }
      return "";
    }
    case R::KIND_ACTIVATION: {
      const std::string unprivileged = reference_policy_.CheckActivation(reference.task, reference.active);
      if (!unprivileged.empty()) return unprivileged;
      if (task != nullptr) task->mutable_config().active = reference.active;
      if (constraint != nullptr) constraint->set_active(reference.active);
      return "";
    }
    case R::KIND_GAINS: {
      if (task == nullptr) return "gains apply to tasks only";
      if (!(reference.lambda > 0 && reference.lambda <= 1)) return "lambda must be in (0, 1]";
      if (!(reference.weight > 0 && std::isfinite(reference.weight))) return "weight must be > 0";
      const std::string outside = reference_policy_.CheckGains(reference.task, reference.lambda, reference.weight);
      if (!outside.empty()) return outside;
      task->mutable_config().lambda = reference.lambda;
      task->mutable_config().weight = reference.weight;
      return "";
    }
    case R::KIND_TORQUE_LIMIT: {
      auto* limits = dynamic_cast<controllers::TorqueLimits*>(constraint);
      if (limits == nullptr) return "not a torque-limit constraint";
      for (int k = 0; k < reference.num_joints; ++k) {
        if (!(reference.value[k] > 0 && std::isfinite(reference.value[k]))) {
          return "torque limit of '" + reference.joint_name[k] + "' must be > 0";
        }
        const std::string outside = reference_policy_.CheckTorqueLimit(reference.joint_name[k], reference.value[k]);
        if (!outside.empty()) return outside;
      }
      try {
        for (int k = 0; k < reference.num_joints; ++k) {
          limits->SetLimit(*robot_, reference.joint_name[k], reference.value[k]);
        }
      } catch (const std::exception& e) {
        return e.what();
      }
      return "";
    }
    default:
      return "unknown kind " + std::to_string(reference.kind);
  }
}

}  // namespace wbc::daemon
