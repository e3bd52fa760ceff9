#pragma once
// Generators of the robot side's state (robot_state_t, with its wrench_t
// readings), the message the daemon's state gate judges: the overload set
// of message_fuzz.h.

#include "inject/message_fuzz.h"
#include "wbc/robot_state_t.hpp"

namespace wbc::inject {

void Randomize(FuzzRandom& r, const WireNames& names, wbc::robot_state_t* m);
void Mutate(FuzzRandom& r, wbc::robot_state_t* m);
void Retime(FuzzRandom& r, const wbc::robot_state_t& live, wbc::robot_state_t* m);
void Nudge(FuzzRandom& r, wbc::robot_state_t* m);
int NegateCount(FuzzRandom& r, wbc::robot_state_t* m);

}  // namespace wbc::inject
