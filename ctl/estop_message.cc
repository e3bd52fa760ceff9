#include "ctl/estop_message.h"

namespace wbc::ctl {

wbc::estop_t BuildEstop(bool stop, const std::string& reason, int64_t utime) {
  wbc::estop_t e{};
  e.utime = utime;
  e.action = stop ? wbc::estop_t::ACTION_STOP : wbc::estop_t::ACTION_RESET;
  e.reason = reason;
  return e;
}

bool ShowsEstop(const wbc::supervisor_status_t& status, bool stop) {
  const bool latched = status.mode == wbc::supervisor_status_t::MODE_ESTOP;
  return stop ? latched : !latched;
}

const char* SupervisorModeName(int8_t mode) {
  using S = wbc::supervisor_status_t;
  switch (mode) {
    case S::MODE_STARTUP: return "startup";
    case S::MODE_TRACK: return "track";
    case S::MODE_HOLD: return "hold";
    case S::MODE_DAMP: return "damp";
    case S::MODE_EXPIRED_HOLD: return "expired-hold";
    case S::MODE_EXPIRED_DAMP: return "expired-damp";
    case S::MODE_FALLEN: return "fallen";
    case S::MODE_ESTOP: return "estop";
  }
  return "unknown";
}

}  // namespace wbc::ctl
