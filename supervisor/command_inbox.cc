#include "supervisor/command_inbox.h"

#include "lcmtypes/lcm_codec.h"
#include "supervisor/command_check.h"

#include <stdexcept>

namespace wbc::supervisor {

CommandInbox::CommandInbox(const std::vector<std::string>& joint_names,
                           CommandSupervisor* supervisor, int64_t max_state_age)
    : joint_names_(joint_names), supervisor_(supervisor), max_state_age_(max_state_age) {
  if (max_state_age_ < 0) throw std::invalid_argument("CommandInbox: max_state_age must be >= 0");
}

CommandInbox::Result CommandInbox::HandlePayload(const void* data, int size) {
  ++received_;
  Result result;
  const auto status = wbc::lcmtypes::DecodeMessage(data, size, &cmd_);
  std::string problem;
  if (status != wbc::lcmtypes::DecodeStatus::kOk) {
    problem = std::string("payload is not a wbc.joint_command_t (") +
              wbc::lcmtypes::DecodeStatusName(status) +
              "); build the sender with the types of lcmtypes/";
  } else {
    if (cmd_.state_seq == expected_state_seq_) answered_ = true;
    problem = CheckCommand(cmd_, joint_names_);
    if (problem.empty() && last_published_ < 0) {
      problem = "a command before any state was published; answer a WBC_STATE (state_seq)";
    } else if (problem.empty() && (cmd_.state_seq > last_published_ ||
                                   cmd_.state_seq < last_published_ - max_state_age_)) {
      problem = "state_seq does not name one of the last " + std::to_string(max_state_age_ + 1) +
                " states published; answer a recent WBC_STATE";
    } else if (problem.empty() && has_owner_ && cmd_.sender != owner_ &&
               now_us_ - owner_last_us_ <= supervisor_->expiry_us()) {
      problem = "a command from a second sender while another one's commands are fresh; one "
                "controller drives the robot at a time";
      ++foreign_;
    }
  }
  if (!problem.empty()) {
    ++rejected_;
    const auto inserted = reported_.insert(problem);
    if (inserted.second) result.new_problem = &*inserted.first;
    return result;
  }
  supervisor_->Accept(cmd_, now_us_, q_);
  has_owner_ = true;
  owner_ = cmd_.sender;
  owner_last_us_ = now_us_;
  result.accepted = true;
  return result;
}

}  // namespace wbc::supervisor
