#pragma once
// The random ids the wbc messages carry to tell their senders apart
// (joint_command_t.sender, robot_state_t.session): drawn once per process,
// never 0, which the messages keep for "none".

#include <cstdint>
#include <random>

namespace wbc::lcmtypes {

inline int64_t RandomId() {
  std::random_device entropy;
  int64_t id = 0;
  while (id == 0) id = (static_cast<int64_t>(entropy()) << 32) ^ entropy();
  return id;
}

}  // namespace wbc::lcmtypes
