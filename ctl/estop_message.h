#pragma once
// wbc-ctl estop and reset: the estop_t they send on <prefix>ESTOP (as
// wbc-estop does) and the supervisor_status_t on <prefix>SUPERVISOR that
// shows it done. No LCM.

#include <cstdint>
#include <string>

#include "wbc/estop_t.hpp"
#include "wbc/supervisor_status_t.hpp"

namespace wbc::ctl {

// ACTION_STOP with `reason` (stop), or ACTION_RESET, stamped utime (us).
wbc::estop_t BuildEstop(bool stop, const std::string& reason, int64_t utime);

// stop: the status shows the e-stop latched (MODE_ESTOP); reset: released
// (any other mode). A fallen robot (MODE_FALLEN) ignores an e-stop: it is
// damped already, and a stop is never seen latched.
bool ShowsEstop(const wbc::supervisor_status_t& status, bool stop);

// supervisor_status_t.mode as a word ("estop", "track", ...).
const char* SupervisorModeName(int8_t mode);

}  // namespace wbc::ctl
