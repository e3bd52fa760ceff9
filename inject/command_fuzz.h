#pragma once
// Generators of the daemon's joint command (joint_command_t), the message
// the robot side's supervisor checks and takes from one sender at a time:
// the overload set of message_fuzz.h.

#include "inject/message_fuzz.h"
#include "wbc/joint_command_t.hpp"

namespace wbc::inject {

void Randomize(FuzzRandom& r, const WireNames& names, wbc::joint_command_t* m);
void Mutate(FuzzRandom& r, wbc::joint_command_t* m);
void Retime(FuzzRandom& r, const wbc::joint_command_t& live, wbc::joint_command_t* m);
void Nudge(FuzzRandom& r, wbc::joint_command_t* m);
int NegateCount(FuzzRandom& r, wbc::joint_command_t* m);

}  // namespace wbc::inject
