#pragma once
// A FaultLog's counts and recent texts into a controller_status_t
// (fault_kind, fault_count, recent_fault), reusing the arrays' storage: a
// status refilled with the same kinds and texts allocates nothing.

#include "faults/fault_log.h"
#include "wbc/controller_status_t.hpp"

namespace wbc::faults {

void FillStatusFaults(const FaultLog& log, wbc::controller_status_t* status);

}  // namespace wbc::faults
