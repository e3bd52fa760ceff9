#include "supervisor/command_check.h"

#include <cmath>

#include "lcmtypes/lcm_codec.h"

namespace wbc::supervisor {
namespace {

// Name of the first non-finite array among the command's numeric arrays.
const char* FirstNonFinite(const wbc::joint_command_t& c, int* index) {
  const std::vector<double>* arrays[] = {&c.q_ref, &c.qd_ref, &c.tau_ff, &c.kp, &c.kd};
  const char* names[] = {"q_ref", "qd_ref", "tau_ff", "kp", "kd"};
  for (int a = 0; a < 5; ++a) {
    const auto& v = *arrays[a];
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) {
        *index = static_cast<int>(i);
        return names[a];
      }
    }
  }
  return nullptr;
}

}  // namespace

std::string CheckCommand(const wbc::joint_command_t& cmd,
                         const std::vector<std::string>& joint_names) {
  if (const char* e = wbc::lcmtypes::ArraySizeError(cmd)) return e;
  const int n = static_cast<int>(joint_names.size());
  if (cmd.num_joints != n)
    return "joint_command_t: num_joints is " + std::to_string(cmd.num_joints) +
           ", the robot has " + std::to_string(n) +
           " joints; send every joint in the order of robot_state_t.joint_name";
  for (int i = 0; i < n; ++i) {
    if (cmd.joint_name[i] != joint_names[i])
      return "joint_command_t: joint_name[" + std::to_string(i) + "] is '" +
             cmd.joint_name[i] + "', expected '" + joint_names[i] +
             "'; send the joints in the order of robot_state_t.joint_name";
  }
  int index = -1;
  if (const char* array = FirstNonFinite(cmd, &index))
    return std::string("joint_command_t: ") + array + "[" + std::to_string(index) +
           "] (" + joint_names[index] + ") is not finite";
  for (int i = 0; i < n; ++i) {
    if (cmd.kp[i] < 0.0 || cmd.kd[i] < 0.0)
      return "joint_command_t: kp and kd must be >= 0; joint '" + joint_names[i] +
             "' has a negative gain";
  }
  if (cmd.mode != wbc::joint_command_t::MODE_HOLD &&
      cmd.mode != wbc::joint_command_t::MODE_TRACK &&
      cmd.mode != wbc::joint_command_t::MODE_DAMP)
    return "joint_command_t: mode " + std::to_string(cmd.mode) +
           " is unknown; use MODE_HOLD (0), MODE_TRACK (1) or MODE_DAMP (2)";
  return std::string();
}

}  // namespace wbc::supervisor
