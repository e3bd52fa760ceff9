#include "sim/sim_options.h"

#include <catch2/catch.hpp>

#include <cstdint>

namespace wbc::sim {
namespace {

TEST_CASE("Options: defaults", "[sim][options]") {
  const SimOptions o = ParseSimOptions({});
  CHECK(o.mode == StepMode::kRealtime);
  CHECK(o.lcm_url == "udpm://239.255.76.67:7667?ttl=0");
  CHECK(o.channel_prefix == "WBC_");
  CHECK(o.duration_s == 0.0);
  CHECK(o.session == 0);  // drawn at random by the bus
  CHECK(o.lockstep_timeout_ms == 100.0);
  CHECK_FALSE(o.lockstep_ack);
  CHECK(o.supervisor.command_expiry_ms == 50.0);
  CHECK(o.supervisor.fall.max_tilt_rad == Approx(M_PI / 4));
  CHECK(o.supervisor.fall.min_height_fraction == 0.6);
  CHECK(o.supervisor.hold_kp_large == 300.0);
  CHECK(o.supervisor.hold_kd_small == 0.5);
  CHECK(o.mjcf_path.find("mjcf/coman_scene.xml") != std::string::npos);
  CHECK_FALSE(o.help);
}

TEST_CASE("Options: values, both spellings", "[sim][options]") {
  const SimOptions o = ParseSimOptions(
      {"--lockstep", "--duration", "0.2", "--lcm-url=memq://", "--channel-prefix", "X_",
       "--lockstep-timeout-ms", "30", "--command-expiry-ms=20", "--fall-tilt-deg", "30",
       "--fall-height-fraction=0.5",
       "--hold-kp", "100", "--hold-kd-small", "0.1", "--mjcf", "/tmp/a.xml"});
  CHECK(o.mode == StepMode::kLockstep);
  CHECK(o.duration_s == 0.2);
  CHECK(o.lcm_url == "memq://");
  CHECK(o.channel_prefix == "X_");
  CHECK(o.lockstep_timeout_ms == 30.0);
  CHECK(o.supervisor.command_expiry_ms == 20.0);
  CHECK(o.supervisor.fall.max_tilt_rad == Approx(M_PI / 6));
  CHECK(o.supervisor.fall.min_height_fraction == 0.5);
  CHECK(o.supervisor.hold_kp_large == 100.0);
  CHECK(o.supervisor.hold_kd_small == 0.1);
  CHECK(o.mjcf_path == "/tmp/a.xml");
  CHECK(ParseSimOptions({"--fast"}).mode == StepMode::kFast);
  CHECK(ParseSimOptions({"--lockstep-ack", "--lockstep"}).lockstep_ack);
  CHECK(ParseSimOptions({"--help"}).help);
}

TEST_CASE("Options: --session takes a non-zero integer, decimal or 0x hex", "[sim][options]") {
  CHECK(ParseSimOptions({"--session", "42"}).session == 42);
  CHECK(ParseSimOptions({"--session=-7"}).session == -7);
  CHECK(ParseSimOptions({"--session", "0x7fffffffffffffff"}).session == INT64_MAX);
  for (const char* bad : {"0", "", "12ab", "0x", "1e3", "99999999999999999999"})
    CHECK_THROWS_WITH(ParseSimOptions({"--session", bad}),
                      Catch::Contains("--session: expected a non-zero integer"));
  CHECK_THROWS_AS(ParseSimOptions({"--session"}), UsageError);
}

TEST_CASE("Options: bad command lines throw UsageError", "[sim][options]") {
  CHECK_THROWS_AS(ParseSimOptions({"--bogus"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--fast", "--lockstep"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--lockstep-ack"}), UsageError);  // realtime
  CHECK_THROWS_AS(ParseSimOptions({"--fast", "--lockstep-ack"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--lockstep", "--lockstep-ack=1"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--duration"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--duration", "-1"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--duration", "1s"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--command-expiry-ms", "0"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--hold-kp", "nan"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--fast=1"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--fall-tilt-deg", "181"}), UsageError);
  CHECK_THROWS_AS(ParseSimOptions({"--fall-height-fraction", "1"}), UsageError);
  CHECK_THROWS_WITH(ParseSimOptions({"--bogus"}), Catch::Contains("--bogus"));
  CHECK_THROWS_WITH(ParseSimOptions({"--damp-after-ms", "500"}),
                    Catch::Contains("only a fall damps"));
  CHECK_THROWS_WITH(ParseSimOptions({"--model", "/tmp/a.xml"}),
                    Catch::Equals("--model is now --mjcf"));
}

}  // namespace
}  // namespace wbc::sim
