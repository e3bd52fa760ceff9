#include "supervisor/command_supervisor.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace wbc::supervisor {

const char* SupervisorModeName(SupervisorMode mode) noexcept {
  switch (mode) {
    case SupervisorMode::kStartup: return "startup";
    case SupervisorMode::kTrack: return "track";
    case SupervisorMode::kHold: return "hold";
    case SupervisorMode::kDamp: return "damp";
    case SupervisorMode::kExpiredHold: return "expired-hold";
    case SupervisorMode::kExpiredDamp: return "expired-damp";
    case SupervisorMode::kFallenDamp: return "fallen-damp";
    case SupervisorMode::kEstopDamp: return "estop-damp";
  }
  return "unknown";
}

int8_t SupervisorModeCode(SupervisorMode mode) noexcept {
  using S = wbc::supervisor_status_t;
  switch (mode) {
    case SupervisorMode::kStartup: return S::MODE_STARTUP;
    case SupervisorMode::kTrack: return S::MODE_TRACK;
    case SupervisorMode::kHold: return S::MODE_HOLD;
    case SupervisorMode::kDamp: return S::MODE_DAMP;
    case SupervisorMode::kExpiredHold: return S::MODE_EXPIRED_HOLD;
    case SupervisorMode::kExpiredDamp: return S::MODE_EXPIRED_DAMP;
    case SupervisorMode::kFallenDamp: return S::MODE_FALLEN;
    case SupervisorMode::kEstopDamp: return S::MODE_ESTOP;
  }
  return S::MODE_STARTUP;
}

CommandSupervisor::CommandSupervisor(SupervisorConfig config)
    : config_(std::move(config)) {
  const std::size_t n = config_.home_q.size();
  if (config_.default_kp.size() != n || config_.default_kd.size() != n)
    throw std::invalid_argument(
        "CommandSupervisor: home_q, default_kp, default_kd must have one entry "
        "per joint");
  if (config_.expiry_us <= 0)
    throw std::invalid_argument("CommandSupervisor: command expiry must be > 0");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(config_.default_kp[i] >= 0.0) || !(config_.default_kd[i] >= 0.0))
      throw std::invalid_argument("CommandSupervisor: default gains must be >= 0");
  }
  for (const auto* limits : {&config_.q_min, &config_.q_max, &config_.v_max}) {
    if (!limits->empty() && limits->size() != n)
      throw std::invalid_argument("CommandSupervisor: q_min, q_max, v_max: one entry per joint or none");
  }
  const bool gain_bounds = !config_.kp_max.empty();
  if (config_.kd_max.empty() == gain_bounds || config_.tau_ff_max.empty() == gain_bounds ||
      (gain_bounds && (config_.kp_max.size() != n || config_.kd_max.size() != n ||
                       config_.tau_ff_max.size() != n)))
    throw std::invalid_argument("CommandSupervisor: kp_max, kd_max, tau_ff_max: one entry per joint each, or none");
  if (!config_.tau_limit.empty() && config_.tau_limit.size() != n)
    throw std::invalid_argument("CommandSupervisor: tau_limit: one entry per joint or none");
  for (const auto* bounds : {&config_.kp_max, &config_.kd_max, &config_.tau_ff_max, &config_.tau_limit}) {
    for (double b : *bounds)
      if (!(b >= 0.0)) throw std::invalid_argument("CommandSupervisor: gain and torque bounds must be >= 0");
  }
  for (std::size_t i = 0; i < config_.v_max.size(); ++i) {
    if (!(config_.v_max[i] > 0.0)) throw std::invalid_argument("CommandSupervisor: v_max must be > 0");
  }
  if (!(config_.dt_s > 0.0)) throw std::invalid_argument("CommandSupervisor: dt_s must be > 0");
  reference_.Resize(static_cast<int>(n));
  if (!config_.tau_limit.empty()) reference_.tau_limit = config_.tau_limit;
  previous_q_.assign(n, 0.0);
  reference_.q_ref = config_.home_q;
  reference_.kp = config_.default_kp;
  reference_.kd = config_.default_kd;
  have_position_ref_ = true;
}

void CommandSupervisor::SetPositionReference(const double* q) noexcept {
  for (int i = 0; i < reference_.size(); ++i) reference_.q_ref[i] = q[i];
  have_position_ref_ = true;
}

void CopyCommandToReference(const wbc::joint_command_t& cmd, JointReference* ref) noexcept {
  for (int i = 0; i < ref->size(); ++i) {
    ref->q_ref[i] = cmd.q_ref[i];
    ref->qd_ref[i] = cmd.qd_ref[i];
    ref->tau_ff[i] = cmd.tau_ff[i];
    ref->kp[i] = cmd.kp[i];
    ref->kd[i] = cmd.kd[i];
  }
}

void CommandSupervisor::Accept(const wbc::joint_command_t& cmd, int64_t now_us,
                               const double* q_measured) noexcept {
  if (mode_ == SupervisorMode::kFallenDamp || mode_ == SupervisorMode::kEstopDamp) {
    ++ignored_commands_;
    return;
  }
  const int n = reference_.size();
  last_accept_us_ = now_us;
  if (mode_ == SupervisorMode::kStartup) have_position_ref_ = false;
  switch (cmd.mode) {
    case wbc::joint_command_t::MODE_TRACK: {
      mode_ = SupervisorMode::kTrack;
      // The position reference before this one (the command overwrites it).
      for (int i = 0; i < n; ++i) previous_q_[i] = have_position_ref_ ? reference_.q_ref[i] : q_measured[i];
      CopyCommandToReference(cmd, &reference_);
      ClampPositionReference(previous_q_.data());
      have_position_ref_ = true;
      break;
    }
    case wbc::joint_command_t::MODE_HOLD:
      mode_ = SupervisorMode::kHold;
      if (!have_position_ref_) SetPositionReference(q_measured);
      for (int i = 0; i < n; ++i) {
        reference_.qd_ref[i] = 0.0;
        reference_.tau_ff[i] = 0.0;
        reference_.kp[i] = cmd.kp[i];
        reference_.kd[i] = cmd.kd[i];
      }
      break;
    default:  // MODE_DAMP; CheckCommand() rejected every other mode
      mode_ = SupervisorMode::kDamp;
      have_position_ref_ = false;
      for (int i = 0; i < n; ++i) {
        reference_.q_ref[i] = q_measured[i];
        reference_.qd_ref[i] = 0.0;
        reference_.tau_ff[i] = 0.0;
        reference_.kp[i] = 0.0;
        reference_.kd[i] = cmd.kd[i];
      }
      break;
  }
  ClampGains();
}

void CommandSupervisor::ClampGains() noexcept {
  if (config_.kp_max.empty()) return;
  bool clamped = false;
  for (int i = 0; i < reference_.size(); ++i) {
    const double kp = std::min(reference_.kp[i], config_.kp_max[i]);
    const double kd = std::min(reference_.kd[i], config_.kd_max[i]);
    const double tau_ff = std::clamp(reference_.tau_ff[i], -config_.tau_ff_max[i], config_.tau_ff_max[i]);
    clamped = clamped || kp != reference_.kp[i] || kd != reference_.kd[i] || tau_ff != reference_.tau_ff[i];
    reference_.kp[i] = kp;
    reference_.kd[i] = kd;
    reference_.tau_ff[i] = tau_ff;
  }
  clamped_gains_ += clamped ? 1 : 0;
}

const JointReference& CommandSupervisor::Update(int64_t now_us,
                                                const double* q_measured) noexcept {
  if (mode_ == SupervisorMode::kStartup || mode_ == SupervisorMode::kFallenDamp ||
      mode_ == SupervisorMode::kEstopDamp) {
    return reference_;
  }
  const int n = reference_.size();
  const int64_t age_us = now_us - last_accept_us_;
  if (age_us <= config_.expiry_us) return reference_;

  if (mode_ == SupervisorMode::kTrack || mode_ == SupervisorMode::kHold ||
      mode_ == SupervisorMode::kDamp) {
    ++expired_periods_;
    const bool was_damping = mode_ == SupervisorMode::kDamp;
    if (!have_position_ref_) SetPositionReference(q_measured);
    for (int i = 0; i < n; ++i) {
      reference_.qd_ref[i] = 0.0;
      reference_.tau_ff[i] = 0.0;
      if (reference_.kd[i] == 0.0) reference_.kd[i] = config_.default_kd[i];
      if (!was_damping && reference_.kp[i] == 0.0) reference_.kp[i] = config_.default_kp[i];
    }
    mode_ = was_damping ? SupervisorMode::kExpiredDamp : SupervisorMode::kExpiredHold;
    if (was_damping) {
      for (int i = 0; i < n; ++i) reference_.kp[i] = 0.0;
    }
  }
  return reference_;
}

void CommandSupervisor::Damp(SupervisorMode mode, const double* q_measured) noexcept {
  mode_ = mode;
  for (int i = 0; i < reference_.size(); ++i) {
    reference_.q_ref[i] = q_measured[i];
    reference_.qd_ref[i] = 0.0;
    reference_.tau_ff[i] = 0.0;
    reference_.kp[i] = 0.0;
    if (reference_.kd[i] == 0.0) reference_.kd[i] = config_.default_kd[i];
  }
  have_position_ref_ = false;
}

void CommandSupervisor::ClampPositionReference(const double* previous) noexcept {
  bool clamped = false;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < reference_.size(); ++i) {
    const double lo_q = config_.q_min.empty() ? -kInf : config_.q_min[i];
    const double hi_q = config_.q_max.empty() ? kInf : config_.q_max[i];
    const double step = config_.v_max.empty() ? kInf : config_.v_max[i] * config_.dt_s;
    const double lo_v = previous[i] - step, hi_v = previous[i] + step;
    const double lo = std::max(lo_q, lo_v), hi = std::min(hi_q, hi_v);
    // A previous reference outside the limits, farther than a step: towards
    // them at the speed limit, not a jump.
    const double q = lo <= hi ? std::clamp(reference_.q_ref[i], lo, hi) : previous[i] < lo_q ? hi_v : lo_v;
    if (q != reference_.q_ref[i]) {
      reference_.q_ref[i] = q;
      ++clamped_joints_;
      clamped = true;
    }
  }
  clamped_commands_ += clamped ? 1 : 0;
}

void CommandSupervisor::SetFallen(const double* q_measured) noexcept {
  if (mode_ != SupervisorMode::kFallenDamp) Damp(SupervisorMode::kFallenDamp, q_measured);
}

void CommandSupervisor::SetEstop(const double* q_measured) noexcept {
  if (mode_ == SupervisorMode::kFallenDamp || mode_ == SupervisorMode::kEstopDamp) return;
  ++estops_;
  Damp(SupervisorMode::kEstopDamp, q_measured);
}

void CommandSupervisor::ResetEstop(const double* q_measured) noexcept {
  if (mode_ != SupervisorMode::kEstopDamp) return;
  mode_ = SupervisorMode::kStartup;
  SetPositionReference(q_measured);
  reference_.kp = config_.default_kp;
  reference_.kd = config_.default_kd;
}

}  // namespace wbc::supervisor
