#pragma once
// Generators of a client's task reference (task_reference_t), the message
// the daemon checks against its stack and acknowledges in its status: the
// overload set of message_fuzz.h. A reference has no seq and no sender:
// its utime is all that Retime can make look like the live client's next.

#include "inject/message_fuzz.h"
#include "wbc/task_reference_t.hpp"

namespace wbc::inject {

void Randomize(FuzzRandom& r, const WireNames& names, wbc::task_reference_t* m);
void Mutate(FuzzRandom& r, wbc::task_reference_t* m);
void Retime(FuzzRandom& r, const wbc::task_reference_t& live, wbc::task_reference_t* m);
void Nudge(FuzzRandom& r, wbc::task_reference_t* m);
int NegateCount(FuzzRandom& r, wbc::task_reference_t* m);

}  // namespace wbc::inject
