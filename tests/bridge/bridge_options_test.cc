// wbc-hwbridge's own options (the supervisor's are tested with
// supervisor/): --session.

#include "bridge/bridge_options.h"

#include <catch2/catch.hpp>

namespace wbc::bridge {
namespace {

TEST_CASE("bridge options: --session gives the states' session, else it is drawn", "[bridge]") {
  CHECK(ParseBridgeOptions({}).session == 0);
  CHECK(ParseBridgeOptions({"--session", "0x2a"}).session == 42);
  CHECK(ParseBridgeOptions({"--session=123456789012"}).session == 123456789012);
  CHECK_THROWS_WITH(ParseBridgeOptions({"--session", "0"}),
                    Catch::Contains("--session: expected a non-zero integer"));
  CHECK_THROWS_AS(ParseBridgeOptions({"--session", "x"}), model::UsageError);
}

}  // namespace
}  // namespace wbc::bridge
