#include "scenario/source_filter.h"

#include <cinttypes>
#include <cstdio>

namespace wbc::scenario {
namespace {

std::string Id(int64_t id) {
  char text[32];
  std::snprintf(text, sizeof(text), "%" PRId64, id);
  return text;
}

}  // namespace

SourceFilter::SourceFilter(const model::RobotModel& robot, int64_t session, int64_t sender)
    : robot_(robot),
      gate_(robot),
      session_(session),
      sender_(sender),
      session_known_(session != 0),
      sender_known_(sender != 0) {
  measured_.Resize(robot);
}

const char* SourceFilter::JudgeState(const wbc::robot_state_t& state, double now_s,
                                     std::string* why) {
  if (session_known_ && state.session != session_) {
    *why = "state seq " + Id(state.seq) + " of session " + Id(state.session) +
           ", not the robot side's " + Id(session_);
    return kOtherSession;
  }
  const std::string error = daemon::DecodeState(state, robot_, measured_);
  if (!error.empty()) {
    *why = "state seq " + Id(state.seq) + ": " + error;
    return kMalformed;
  }
  if (taken_any_ && now_s - last_taken_s_ > kResumeAfterS) gate_.Resume();
  const daemon::StateGate::Verdict verdict = gate_.Check(state.session, measured_, why);
  if (verdict != daemon::StateGate::Verdict::kAccepted &&
      verdict != daemon::StateGate::Verdict::kNewSession)
    return daemon::StateGate::Name(verdict);
  session_ = state.session;
  session_known_ = true;
  taken_any_ = true;
  last_taken_s_ = now_s;
  return nullptr;
}

const char* SourceFilter::JudgeStatus(const wbc::controller_status_t& status,
                                      bool answers_taken_state, bool already_answered,
                                      std::string* why) {
  if (sender_known_ && status.sender != sender_) {
    *why = "status for state seq " + Id(status.state_seq) + " from sender " + Id(status.sender) +
           ", not the daemon's " + Id(sender_);
    return kOtherSender;
  }
  if (!answers_taken_state) {
    *why = "status from sender " + Id(status.sender) + " for state seq " + Id(status.state_seq) +
           ", which is no state the runner took";
    return kAnswersNoState;
  }
  if (already_answered) {
    *why = "status from sender " + Id(status.sender) + " for state seq " + Id(status.state_seq) +
           ", which a status taken before answered";
    return kDuplicateAnswer;
  }
  sender_ = status.sender;
  sender_known_ = true;
  return nullptr;
}

}  // namespace wbc::scenario
