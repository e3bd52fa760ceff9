#pragma once
// Generators of the two short signals to the robot side: the runner's
// state_ack_t (a lockstep sim steps on it) and the soft e-stop estop_t: the
// overload set of message_fuzz.h.
//
// No well-typed e-stop the fuzzer sends is a STOP (Disarm makes every one
// something else, whichever generator made it): anyone on the bus may stop
// the robot, that is what a soft e-stop is for, and the sim obeys it by
// damping until a reset; a STOP from the fuzzer would test the e-stop, not
// the robot side's defences. Every other action (RESET, which changes
// nothing unless stopped, and values that are no action) and every
// malformed e-stop payload (garbage_payloads.h) is sent.

#include "inject/message_fuzz.h"
#include "wbc/estop_t.hpp"
#include "wbc/state_ack_t.hpp"

namespace wbc::inject {

void Randomize(FuzzRandom& r, const WireNames& names, wbc::state_ack_t* m);
void Mutate(FuzzRandom& r, wbc::state_ack_t* m);
void Retime(FuzzRandom& r, const wbc::state_ack_t& live, wbc::state_ack_t* m);
void Nudge(FuzzRandom& r, wbc::state_ack_t* m);
int NegateCount(FuzzRandom& r, wbc::state_ack_t* m);

void Randomize(FuzzRandom& r, const WireNames& names, wbc::estop_t* m);
void Mutate(FuzzRandom& r, wbc::estop_t* m);
void Retime(FuzzRandom& r, const wbc::estop_t& live, wbc::estop_t* m);
void Nudge(FuzzRandom& r, wbc::estop_t* m);
int NegateCount(FuzzRandom& r, wbc::estop_t* m);
// A STOP becomes a RESET or a value that is no action; the rest stays.
void Disarm(FuzzRandom& r, wbc::estop_t* m);

}  // namespace wbc::inject
