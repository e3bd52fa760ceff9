#pragma once
// The names the generators put into messages besides invented ones: joint
// and sensor frame names as the robot side sends them, task and constraint
// names as the daemon reports them. Real names make a forged message reach
// further into a receiver (past its name check, into its value checks).
// Learnt from the latest real state and status heard (replaced, never
// appended to: bounded whatever arrives), built-in COMAN names until then.

#include <string>
#include <vector>

#include "wbc/controller_status_t.hpp"
#include "wbc/robot_state_t.hpp"

namespace wbc::inject {

struct WireNames {
  std::vector<std::string> joints;  // in the robot's order
  std::vector<std::string> frames;  // force/torque sensor frames
  std::vector<std::string> tasks;   // tasks and constraints of the stack
};

// A few of COMAN's joints, frames and the squat stack's task names.
WireNames DefaultWireNames();

// Takes the joint and frame names of a state, the task and constraint
// names of a status (when it has any).
void LearnNames(const wbc::robot_state_t& state, WireNames* names);
void LearnNames(const wbc::controller_status_t& status, WireNames* names);

}  // namespace wbc::inject
