// wbc-busfuzz's command line: the defaults, the modes, the errors.

#include <catch2/catch.hpp>

#include "inject/busfuzz_options.h"
#include "model/command_line.h"

using namespace wbc::inject;

TEST_CASE("wbc-busfuzz's options", "[inject]") {
  const BusfuzzOptions defaults = ParseBusfuzzOptions({});
  CHECK(defaults.prefix == "WBC_");
  CHECK(defaults.kinds == std::vector<FuzzKind>{FuzzKind::kRandom, FuzzKind::kGarbage,
                                                FuzzKind::kMutate, FuzzKind::kSpoof});
  const BusfuzzOptions o = ParseBusfuzzOptions(
      {"--seed=12", "--rate", "50", "--duration", "0", "--mode", "spoof,replay", "--log", "a.lcmlog",
       "--channel-prefix", "X_", "--lcm-url", "udpm://239.255.76.67:7785?ttl=0"});
  CHECK(o.seed == 12);
  CHECK(o.rate_hz == 50.0);
  CHECK(o.duration_s == 0.0);
  CHECK(o.kinds == std::vector<FuzzKind>{FuzzKind::kSpoof, FuzzKind::kReplay});
  CHECK(o.log == "a.lcmlog");
  CHECK(o.prefix == "X_");
  CHECK(ParseBusfuzzOptions({"--mode", "all", "--log", "a"}).kinds.back() == FuzzKind::kReplay);
  CHECK(ParseBusfuzzOptions({"--help"}).help);

  using wbc::model::UsageError;
  CHECK_THROWS_AS(ParseBusfuzzOptions({"--bogus"}), UsageError);
  CHECK_THROWS_WITH(ParseBusfuzzOptions({"--mode", "replay"}), Catch::Contains("needs --log"));
  CHECK_THROWS_WITH(ParseBusfuzzOptions({"--mode", "fast"}), Catch::Contains("unknown mode 'fast'"));
  CHECK_THROWS_WITH(ParseBusfuzzOptions({"--mode", "random,"}), Catch::Contains("unknown mode ''"));
  CHECK_THROWS_WITH(ParseBusfuzzOptions({"--seed", "-1"}), Catch::Contains("--seed"));
  CHECK_THROWS_WITH(ParseBusfuzzOptions({"--seed", "1x"}), Catch::Contains("--seed"));
  CHECK_THROWS_AS(ParseBusfuzzOptions({"--rate", "0"}), UsageError);
  CHECK_THROWS_AS(ParseBusfuzzOptions({"--duration", "-1"}), UsageError);
  CHECK_THROWS_AS(ParseBusfuzzOptions({"--log"}), UsageError);
}
