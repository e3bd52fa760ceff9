// wbc-ctl estop and reset (ctl/estop_message.h): the message, and the
// supervisor status that shows each done.

#include "ctl/estop_message.h"

#include <string>

#include <catch2/catch.hpp>

#include "lcmtypes/lcm_codec.h"

namespace wbc::ctl {
namespace {

using S = wbc::supervisor_status_t;

TEST_CASE("estop sends STOP with its reason, reset sends RESET", "[ctl]") {
  const wbc::estop_t stop = BuildEstop(true, "hand caught", 42);
  CHECK(stop.action == wbc::estop_t::ACTION_STOP);
  CHECK(stop.reason == "hand caught");
  CHECK(stop.utime == 42);
  CHECK(BuildEstop(false, "", 43).action == wbc::estop_t::ACTION_RESET);
  std::vector<uint8_t> buffer;
  CHECK(lcmtypes::EncodeMessage(stop, &buffer) > 0);
}

TEST_CASE("the e-stop is seen latched in MODE_ESTOP, released in any other mode", "[ctl]") {
  S s{};
  s.mode = S::MODE_ESTOP;
  CHECK(ShowsEstop(s, true));
  CHECK_FALSE(ShowsEstop(s, false));
  for (const int8_t mode : {S::MODE_STARTUP, S::MODE_TRACK, S::MODE_HOLD, S::MODE_DAMP,
                            S::MODE_EXPIRED_HOLD, S::MODE_EXPIRED_DAMP, S::MODE_FALLEN}) {
    s.mode = mode;
    INFO(SupervisorModeName(mode));
    CHECK_FALSE(ShowsEstop(s, true));
    CHECK(ShowsEstop(s, false));
  }
  CHECK(std::string(SupervisorModeName(S::MODE_ESTOP)) == "estop");
  CHECK(std::string(SupervisorModeName(S::MODE_FALLEN)) == "fallen");
  CHECK(std::string(SupervisorModeName(99)) == "unknown");
}

}  // namespace
}  // namespace wbc::ctl
