#include "sim/command_inbox.h"

#include "lcmtypes/lcm_codec.h"
#include "sim/command_check.h"

namespace wbc::sim {

CommandInbox::CommandInbox(const std::vector<std::string>& joint_names,
                           CommandSupervisor* supervisor)
    : joint_names_(joint_names), supervisor_(supervisor) {}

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
  }
  if (!problem.empty()) {
    ++rejected_;
    const auto inserted = reported_.insert(problem);
    if (inserted.second) result.new_problem = &*inserted.first;
    return result;
  }
  supervisor_->Accept(cmd_, now_us_, q_);
  result.accepted = true;
  return result;
}

}  // namespace wbc::sim
