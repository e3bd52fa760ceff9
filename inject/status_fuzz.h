#pragma once
// Generators of the daemon's status (controller_status_t), the message the
// scenario runner and wbc-ctl judge the daemon by: the overload set of
// message_fuzz.h. A forged status with the daemon's sender id and the next
// seq is what a listener that follows the daemon's id must still survive.

#include "inject/message_fuzz.h"
#include "wbc/controller_status_t.hpp"

namespace wbc::inject {

void Randomize(FuzzRandom& r, const WireNames& names, wbc::controller_status_t* m);
void Mutate(FuzzRandom& r, wbc::controller_status_t* m);
void Retime(FuzzRandom& r, const wbc::controller_status_t& live, wbc::controller_status_t* m);
void Nudge(FuzzRandom& r, wbc::controller_status_t* m);
int NegateCount(FuzzRandom& r, wbc::controller_status_t* m);

}  // namespace wbc::inject
