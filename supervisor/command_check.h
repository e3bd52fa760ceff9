#pragma once
// Validation of an incoming joint command against the sim's joint order.

#include <string>
#include <vector>

#include "wbc/joint_command_t.hpp"

namespace wbc::supervisor {

// Returns an empty string when cmd may be applied, otherwise one line saying
// what is wrong and what the sender must do. A command is rejected when:
// its arrays do not have num_joints entries; num_joints differs from
// joint_names.size(); joint_name differs from joint_names anywhere (never
// reordered); any q_ref, qd_ref, tau_ff, kp, kd is not finite; a gain is
// negative; mode is not MODE_HOLD, MODE_TRACK or MODE_DAMP.
// The message names the first problem found (so equal problems give equal
// messages, for report-once logging). Allocates only when it rejects.
std::string CheckCommand(const wbc::joint_command_t& cmd,
                         const std::vector<std::string>& joint_names);

}  // namespace wbc::supervisor
