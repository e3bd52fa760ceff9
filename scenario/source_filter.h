#pragma once
// The runner trusts only its own children. Any process that reaches the bus
// can publish a WBC_STATE or a WBC_STATUS; taken as they come, a forged state
// could set t = 0 or end a run with a made-up utime, and a forged status be
// counted as the daemon's answer (a solver failure). So every message is
// judged before it counts:
//
//  - a state must carry the session of the robot side (wbc-sim or
//    wbc-hwbridge --session, robot_state_t.session), decode for the runner's
//    model (daemon::DecodeState) and continue that session's stream by
//    wbcd's own rules (daemon::StateGate: seq and utime grow, utime by at
//    most 0.1 s, joints, speeds, forces and the base within bounds), so a
//    copy of a real state with a bumped seq and a leap in utime is ignored
//    too. After kResumeAfterS without a taken state the next may leap in
//    time (a robot side that paused), as wbcd's after a stale period;
//  - a status must carry the daemon's sender (wbcd --sender,
//    controller_status_t.sender) and answer a state the runner took, and
//    be the first to answer it: wbcd answers each state once, so a second
//    status for the same state (a copy of the real one, mutated, which can
//    only come after it) is ignored rather than replace the first.
//
// The runner draws both ids for the children it starts. Attaching, it does
// not know them: it follows the first session whose state is taken and the
// first sender whose status answers a taken state.
//
// A message that is ignored is only given a kind (a static string, for
// faults::FaultLog), never kept: memory stays bounded whatever arrives. A
// forger that copies the trusted ids and stays within the stream's rules is
// not told apart (only the commands' key authenticates, and it covers
// commands only).

#include <cstdint>
#include <string>

#include "daemon/measured_state.h"
#include "daemon/state_gate.h"
#include "model/robot_model.h"
#include "wbc/controller_status_t.hpp"
#include "wbc/robot_state_t.hpp"

namespace wbc::scenario {

class SourceFilter {
 public:
  // The kinds of ignored messages, besides the gate's (StateGate::Name).
  static constexpr const char* kOtherSession = "other_session";
  static constexpr const char* kMalformed = "malformed";
  // With --key (the runner checks it before the filter): no valid tag.
  static constexpr const char* kUnauthenticated = "unauthenticated";
  static constexpr const char* kOtherSender = "other_sender";
  static constexpr const char* kAnswersNoState = "answers_no_state";
  static constexpr const char* kDuplicateAnswer = "duplicate_answer";
  // Larger than wbcd's default --stale-ms (0.1 s): a forged leap must not
  // be taken after a hiccup of a loaded machine.
  static constexpr double kResumeAfterS = 1.0;

  // session, sender: the children's ids; 0: follow the first heard
  // (attach). robot must outlive the filter.
  SourceFilter(const model::RobotModel& robot, int64_t session, int64_t sender);

  // nullptr when `state` is taken (it then continues the stream), else the
  // kind it is ignored as, with one line saying why in *why. now_s: a
  // monotonic clock, seconds.
  const char* JudgeState(const wbc::robot_state_t& state, double now_s, std::string* why);
  // The same for a status; answers_taken_state: its state_seq is that of a
  // state JudgeState took.
  // already_answered: a status for that state was taken before.
  const char* JudgeStatus(const wbc::controller_status_t& status, bool answers_taken_state,
                          bool already_answered, std::string* why);
  const char* JudgeStatus(const wbc::controller_status_t& status, bool answers_taken_state,
                          std::string* why) {
    return JudgeStatus(status, answers_taken_state, false, why);
  }

  // The ids followed, once known (given, or heard when attached).
  bool knows_session() const { return session_known_; }
  bool knows_sender() const { return sender_known_; }
  int64_t session() const { return session_; }
  int64_t sender() const { return sender_; }

 private:
  const model::RobotModel& robot_;
  daemon::StateGate gate_;
  daemon::MeasuredState measured_;  // decoding target
  int64_t session_, sender_;
  bool session_known_, sender_known_;
  bool taken_any_ = false;
  double last_taken_s_ = 0.0;
};

}  // namespace wbc::scenario
