#include "daemon/state_gate.h"

#include <cmath>
#include <cstdio>

namespace wbc::daemon {
namespace {

constexpr double kGravity = 9.81;

template <class... Args>
std::string Format(const char* format, Args... args) {
  char text[256];
  std::snprintf(text, sizeof(text), format, args...);
  return text;
}

}  // namespace

const char* StateGate::Name(Verdict v) {
  switch (v) {
    case Verdict::kAccepted: return "accepted";
    case Verdict::kNewSession: return "new_session";
    case Verdict::kOtherSession: return "other_session";
    case Verdict::kSeqNotGrowing: return "seq_not_growing";
    case Verdict::kSeqLeap: return "seq_leap";
    case Verdict::kUtimeNotGrowing: return "utime_not_growing";
    case Verdict::kUtimeLeap: return "utime_leap";
    case Verdict::kJointOutsideLimits: return "joint_outside_limits";
    case Verdict::kJointTooFast: return "joint_too_fast";
    case Verdict::kForceTooLarge: return "force_too_large";
    case Verdict::kBaseJump: return "base_jump";
  }
  return "unknown";
}

StateGate::StateGate(const model::RobotModel& robot, StateGateLimits limits)
    : robot_(robot), limits_(limits), q_(Eigen::VectorXd::Zero(robot.nq())) {
  if (limits_.max_force_n <= 0.0) limits_.max_force_n = 10.0 * robot.total_mass() * kGravity;
}

int64_t StateGate::refused() const {
  int64_t n = 0;
  for (int v = static_cast<int>(Verdict::kOtherSession); v < kNumVerdicts; ++v) n += counts_[v];
  return n;
}

StateGate::Verdict StateGate::Refuse(Verdict v, int64_t seq, const std::string& what, std::string* why) {
  ++counts_[static_cast<int>(v)];
  *why = "state seq " + std::to_string(seq) + " refused: " + what;
  return v;
}

StateGate::Verdict StateGate::Check(int64_t session, const MeasuredState& s, std::string* why) {
  // Texts are built for refusals only: an accepted state costs no allocation.
  const bool new_session = !has_last_ || session != session_;
  if (limits_.only_session != 0 && session != limits_.only_session)
    return Refuse(Verdict::kOtherSession, s.seq,
                  Format("session %llx, not %llx (--session)", static_cast<unsigned long long>(session),
                         static_cast<unsigned long long>(limits_.only_session)),
                  why);
  if (new_session && has_last_ && !resumed_)
    return Refuse(Verdict::kOtherSession, s.seq,
                  Format("session %llx while session %llx's stream is live (a new session is taken "
                         "once the current one went stale)",
                         static_cast<unsigned long long>(session), static_cast<unsigned long long>(session_)),
                  why);
  const bool continues = !new_session && !resumed_;  // judged against the last accepted
  if (continues) {
    if (s.seq <= seq_)
      return Refuse(Verdict::kSeqNotGrowing, s.seq, "seq not above the last accepted " + std::to_string(seq_), why);
    if (s.utime <= utime_)
      return Refuse(Verdict::kUtimeNotGrowing, s.seq, "utime not above the last accepted state's", why);
    const double step_s = (s.utime - utime_) * 1e-6;
    if (step_s > limits_.max_step_s)
      return Refuse(Verdict::kUtimeLeap, s.seq,
                    Format("utime %.3f s after the last accepted state's (at most %.3f s)", step_s,
                           limits_.max_step_s),
                    why);
    const double max_seq_step = 1.0 + step_s / limits_.min_state_period_s;
    // s.seq > seq_: the difference as unsigned cannot overflow.
    const double seq_step = static_cast<double>(static_cast<uint64_t>(s.seq) - static_cast<uint64_t>(seq_));
    if (seq_step > max_seq_step)
      return Refuse(Verdict::kSeqLeap, s.seq,
                    Format("seq %.0f after the last accepted, in %.4f s of utime (at most %.0f)", seq_step,
                           step_s, max_seq_step),
                    why);
  }
  const double dt = continues ? (s.utime - utime_) * 1e-6 : 0.0;
  const auto& joints = robot_.description().joints;
  for (int j = 0; j < robot_.num_joints(); ++j) {
    const double q = s.q(robot_.qpos_address(j));
    const auto& l = joints[j].limits;
    if (q < l.lower - limits_.joint_margin_rad || q > l.upper + limits_.joint_margin_rad)
      return Refuse(Verdict::kJointOutsideLimits, s.seq,
                    Format("%s at %.4f rad, outside its limits by more than %.2f rad", robot_.joint_names()[j].c_str(), q,
                                 limits_.joint_margin_rad),
                    why);
    const double v_max = limits_.speed_factor * l.velocity;
    const double qd = s.v(robot_.dof_address(j));
    if (std::abs(qd) > v_max)
      return Refuse(Verdict::kJointTooFast, s.seq,
                    Format("%s at %.3f rad/s (at most %.3f)", robot_.joint_names()[j].c_str(), qd, v_max), why);
    if (continues) {
      const double step = std::abs(q - q_(robot_.qpos_address(j)));
      const double max_step = v_max * dt + limits_.step_margin_rad;
      if (step > max_step)
        return Refuse(Verdict::kJointTooFast, s.seq,
                      Format("%s moved %.4f rad since the last accepted state (at most %.4f)",
                             robot_.joint_names()[j].c_str(), step, max_step),
                      why);
    }
  }
  for (const MeasuredWrench& w : s.wrenches) {
    if (w.force_S.norm() > limits_.max_force_n)
      return Refuse(Verdict::kForceTooLarge, s.seq,
                    Format("%s reads %.1f N (at most %.1f)", w.frame.c_str(), w.force_S.norm(), limits_.max_force_n),
                    why);
  }
  if (continues) {
    const double base_step = (s.q.head<3>() - q_.head<3>()).norm();
    if (base_step > limits_.max_base_step_m)
      return Refuse(Verdict::kBaseJump, s.seq,
                    Format("the base moved %.3f m since the last accepted state (at most %.3f)",
                                 base_step, limits_.max_base_step_m),
                    why);
  }
  has_last_ = true;
  resumed_ = false;
  session_ = session;
  seq_ = s.seq;
  utime_ = s.utime;
  q_ = s.q;
  const Verdict v = new_session ? Verdict::kNewSession : Verdict::kAccepted;
  ++counts_[static_cast<int>(v)];
  return v;
}

}  // namespace wbc::daemon
