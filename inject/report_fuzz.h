#pragma once
// Generators of the reports nobody in the loop acts on but tools read: the
// robot side's supervisor_status_t and bridge_status_t, the planner's
// plan_check_t (wbc-ctl, wbc-scenario's log, lcm-spy): the overload set of
// message_fuzz.h. They carry no seq or sender; Retime moves their utime.

#include "inject/message_fuzz.h"
#include "wbc/bridge_status_t.hpp"
#include "wbc/plan_check_t.hpp"
#include "wbc/supervisor_status_t.hpp"

namespace wbc::inject {

void Randomize(FuzzRandom& r, const WireNames& names, wbc::supervisor_status_t* m);
void Mutate(FuzzRandom& r, wbc::supervisor_status_t* m);
void Retime(FuzzRandom& r, const wbc::supervisor_status_t& live, wbc::supervisor_status_t* m);
void Nudge(FuzzRandom& r, wbc::supervisor_status_t* m);
int NegateCount(FuzzRandom& r, wbc::supervisor_status_t* m);

void Randomize(FuzzRandom& r, const WireNames& names, wbc::bridge_status_t* m);
void Mutate(FuzzRandom& r, wbc::bridge_status_t* m);
void Retime(FuzzRandom& r, const wbc::bridge_status_t& live, wbc::bridge_status_t* m);
void Nudge(FuzzRandom& r, wbc::bridge_status_t* m);
int NegateCount(FuzzRandom& r, wbc::bridge_status_t* m);

void Randomize(FuzzRandom& r, const WireNames& names, wbc::plan_check_t* m);
void Mutate(FuzzRandom& r, wbc::plan_check_t* m);
void Retime(FuzzRandom& r, const wbc::plan_check_t& live, wbc::plan_check_t* m);
void Nudge(FuzzRandom& r, wbc::plan_check_t* m);
int NegateCount(FuzzRandom& r, wbc::plan_check_t* m);

}  // namespace wbc::inject
