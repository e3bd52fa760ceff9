#pragma once
// The daemon's check of each decoded state against the stream it claims to
// continue, before the controller sees it. Within a session
// (robot_state_t.session) seq and utime must grow, utime by at most
// max_step_s; every state's joints must be within their limits plus
// joint_margin_rad and move no faster than speed_factor times their
// velocity limits (in qd and from the last accepted state), its forces
// below max_force_n and its base within max_base_step_m of the last
// accepted one, and seq by at most one per min_state_period_s of utime. A
// refused state changes nothing: the stream that follows is
// judged against the last accepted state, so a forged state never blocks
// it. A state of another session is refused while the current session's
// stream is live (a forged session id cannot take the robot over, nor
// reset the controller); once it went stale (Resume: a sim or bridge that
// stopped) the next state starts the stream again, judged by the absolute
// bounds only: of a new session (Verdict::kNewSession), and the caller
// resynchronises on it, or of the same one, at any seq and utime (a forged
// state taken in a stale moment so locks the real stream out for at most
// one more stale period). With only_session (wbcd --session) every other
// session is refused, even as the first state.
//
// What it cannot tell: a state forged with the live session's id and a
// plausible next seq and utime is a state like any other (states are not
// signed). The rules bound what one can do: it must stay within the limits
// and the speeds of the last accepted state, and the real states it
// displaces (their seq or utime no longer above it) are at most max_step_s
// of the stream.

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "daemon/measured_state.h"
#include "model/robot_model.h"

namespace wbc::daemon {

struct StateGateLimits {
  double joint_margin_rad = 0.1;
  double speed_factor = 3.0;         // x each joint's URDF velocity limit
  double step_margin_rad = 0.01;     // added to a joint's largest step (sensor noise)
  double max_step_s = 0.1;           // utime's largest step within a session
  double max_force_n = 0.0;          // 0: ten times the robot's weight
  double max_base_step_m = 0.05;     // base position, per state
  // seq's largest step: 1 + the utime step over this (states come at most
  // this often), so that one forged seq cannot refuse the stream after it.
  double min_state_period_s = 1e-4;
  int64_t only_session = 0;          // != 0: every other session is refused
};

class StateGate {
 public:
  enum class Verdict {
    kAccepted,
    kNewSession,        // accepted, as the first state of a new stream
    kOtherSession,      // another session while the current one is live
    kSeqNotGrowing,
    kSeqLeap,           // seq beyond what the utime step allows
    kUtimeNotGrowing,
    kUtimeLeap,
    kJointOutsideLimits,
    kJointTooFast,      // qd, or the step from the last accepted state
    kForceTooLarge,
    kBaseJump,
  };
  static constexpr int kNumVerdicts = static_cast<int>(Verdict::kBaseJump) + 1;
  // "seq_not_growing", ... for counts and messages.
  static const char* Name(Verdict v);

  StateGate(const model::RobotModel& robot, StateGateLimits limits = {});

  // Judges `state` of `session`; on kAccepted and kNewSession it becomes
  // the last accepted state. *why: one line for a refusal (set only then).
  Verdict Check(int64_t session, const MeasuredState& state, std::string* why);
  // The stream was stale: the next state starts it again (any session,
  // seq and utime).
  void Resume() { resumed_ = true; }

  int64_t count(Verdict v) const { return counts_[static_cast<int>(v)]; }
  int64_t refused() const;

 private:
  // Counts a refusal and writes "state seq N refused: <what>" into *why.
  Verdict Refuse(Verdict v, int64_t seq, const std::string& what, std::string* why);

  const model::RobotModel& robot_;
  StateGateLimits limits_;
  std::array<int64_t, kNumVerdicts> counts_{};
  bool has_last_ = false, resumed_ = false;
  int64_t session_ = 0, seq_ = 0, utime_ = 0;
  Eigen::VectorXd q_;  // (nq) the last accepted state's
};

}  // namespace wbc::daemon
