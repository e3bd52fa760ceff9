#include "supervisor/command_inbox.h"

#include "lcmtypes/lcm_codec.h"
#include "supervisor/command_check.h"

#include <stdexcept>

namespace wbc::supervisor {

CommandInbox::CommandInbox(const std::vector<std::string>& joint_names,
                           CommandSupervisor* supervisor, int64_t max_state_age,
                           const MessageAuthenticator* authenticator)
    : joint_names_(joint_names),
      supervisor_(supervisor),
      max_state_age_(max_state_age),
      authenticator_(authenticator) {
  if (max_state_age_ < 0) throw std::invalid_argument("CommandInbox: max_state_age must be >= 0");
}

std::string CommandInbox::Problem(const void* data, int size) {
  const auto status = wbc::lcmtypes::DecodeMessage(data, size, &cmd_);
  if (status != wbc::lcmtypes::DecodeStatus::kOk)
    return std::string("payload is not a wbc.joint_command_t (") +
           wbc::lcmtypes::DecodeStatusName(status) +
           "); build the sender with the types of lcmtypes/";
  if (authenticator_ != nullptr && !authenticator_->Verify(cmd_, data, size)) {
    ++unauthenticated_;
    return cmd_.auth_tag_size == 0
               ? "a command without an authentication tag while this side has a key; give the "
                 "sender the same --key"
               : "a command whose authentication tag does not verify with this side's key: "
                 "another key, or a forged or corrupted command";
  }
  if (cmd_.state_seq == expected_state_seq_) answered_ = true;
  std::string problem = CheckCommand(cmd_, joint_names_);
  if (!problem.empty()) return problem;
  if (last_published_ < 0)
    return "a command before any state was published; answer a WBC_STATE (state_seq)";
  if (cmd_.state_seq > last_published_ || cmd_.state_seq < last_published_ - max_state_age_)
    return "state_seq does not name one of the last " + std::to_string(max_state_age_ + 1) +
           " states published; answer a recent WBC_STATE";
  if (authenticator_ != nullptr && (owner_.Replays(cmd_) || previous_owner_.Replays(cmd_))) {
    ++replayed_;
    return "a command whose seq is not above the last accepted from its sender: a replay";
  }
  if (owner_.known && cmd_.sender != owner_.id &&
      now_us_ - owner_last_us_ <= supervisor_->expiry_us()) {
    ++foreign_;
    return "a command from a second sender while another one's commands are fresh; one "
           "controller drives the robot at a time";
  }
  return problem;  // empty
}

CommandInbox::Result CommandInbox::HandlePayload(const void* data, int size) {
  ++received_;
  Result result;
  const std::string problem = Problem(data, size);
  if (!problem.empty()) {
    ++rejected_;
    // At most kMaxReported distinct texts are kept (a sender can make them
    // up, e.g. with invented joint names); the rest are counted only.
    if (reported_.size() < kMaxReported) {
      const auto inserted = reported_.insert(problem);
      if (inserted.second) result.new_problem = &*inserted.first;
    } else if (reported_.count(problem) == 0) {
      ++unreported_;
    }
    return result;
  }
  supervisor_->Accept(cmd_, now_us_, q_);
  if (owner_.known && cmd_.sender != owner_.id) previous_owner_ = owner_;  // a takeover
  owner_ = {true, cmd_.sender, cmd_.seq};
  owner_last_us_ = now_us_;
  result.accepted = true;
  return result;
}

}  // namespace wbc::supervisor
