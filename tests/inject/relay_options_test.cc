#include "inject/relay_options.h"

#include <catch2/catch.hpp>

namespace wbc::inject {
namespace {

using Args = std::vector<std::string>;
const Args kUrls{"--robot-url", "udpm://239.255.76.67:7795?ttl=0", "--controller-url",
                 "udpm://239.255.76.67:7796?ttl=0"};

Args WithUrls(Args more) {
  Args args = kUrls;
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST_CASE("Relay options: defaults", "[inject][relay]") {
  const RelayOptions o = ParseRelayOptions(kUrls);
  CHECK(o.robot_url == "udpm://239.255.76.67:7795?ttl=0");
  CHECK(o.controller_url == "udpm://239.255.76.67:7796?ttl=0");
  CHECK(o.channel_prefix == "WBC_");
  CHECK(o.to_controller == Args{"STATE", "REFERENCE"});
  CHECK(o.to_robot == Args{"COMMAND", "STATUS", "PLAN"});
  CHECK(o.drop == 0.0);
  CHECK(o.drop_channels == Args{"STATE", "COMMAND"});
  CHECK(o.seed == 1);
  CHECK_FALSE(o.help);
}

TEST_CASE("Relay options: values, both spellings", "[inject][relay]") {
  const RelayOptions o = ParseRelayOptions(
      {"--robot-url=memq://", "--controller-url", "udpm://239.255.76.67:7797", "--channel-prefix",
       "X_", "--drop=0.25", "--drop-channels", "STATUS", "--seed", "18446744073709551615",
       "--to-controller", "STATE", "--to-robot=COMMAND,STATUS,STATE_ACK"});
  CHECK(o.robot_url == "memq://");
  CHECK(o.controller_url == "udpm://239.255.76.67:7797");
  CHECK(o.channel_prefix == "X_");
  CHECK(o.drop == 0.25);
  CHECK(o.drop_channels == Args{"STATUS"});
  CHECK(o.seed == 18446744073709551615ull);
  CHECK(o.to_controller == Args{"STATE"});
  CHECK(o.to_robot == Args{"COMMAND", "STATUS", "STATE_ACK"});
}

TEST_CASE("Relay options: --help needs no URL", "[inject][relay]") {
  CHECK(ParseRelayOptions({"--help"}).help);
  CHECK_THROWS_WITH(ParseRelayOptions({"--help=1"}), Catch::Contains("takes no value"));
}

TEST_CASE("Relay options: bad command lines name the option", "[inject][relay]") {
  struct Case {
    Args args;
    const char* message;
  };
  const std::vector<Case> cases{
      {{}, "--robot-url: required"},
      {{"--robot-url", "memq://"}, "--controller-url: required"},
      // The same bus with other options is still the same bus.
      {{"--robot-url", "udpm://239.255.76.67:7795?ttl=0", "--controller-url",
        "udpm://239.255.76.67:7795?ttl=1"},
       "name the same bus"},
      {WithUrls({"--drop", "1.5"}), "--drop: expected a fraction in [0, 1]"},
      {WithUrls({"--drop", "-0.1"}), "--drop: expected a number >="},
      {WithUrls({"--drop", "x"}), "--drop: expected a number"},
      {WithUrls({"--drop"}), "--drop: expects a value"},
      {WithUrls({"--seed", "-1"}), "--seed: expected an unsigned integer"},
      {WithUrls({"--seed", "1.5"}), "--seed: expected an unsigned integer"},
      {WithUrls({"--seed", "99999999999999999999"}), "--seed: expected an unsigned integer"},
      {WithUrls({"--drop-channels", "STATE,,COMMAND"}), "--drop-channels: expected channel names"},
      {WithUrls({"--drop-channels", ""}), "--drop-channels: expected channel names"},
      {WithUrls({"--to-robot", "COMMAND,COMMAND"}), "--to-robot: COMMAND is listed twice"},
      {WithUrls({"--to-robot", "COMMAND,STATE"}), "STATE is in both --to-controller and --to-robot"},
      {WithUrls({"--drop-channels", "ESTOP"}), "--drop-channels: ESTOP is not forwarded"},
      {WithUrls({"--lcm-url", "memq://"}), "unknown option '--lcm-url'"},
  };
  for (const Case& c : cases) {
    INFO(c.message);
    CHECK_THROWS_AS(ParseRelayOptions(c.args), UsageError);
    CHECK_THROWS_WITH(ParseRelayOptions(c.args), Catch::Contains(c.message));
  }
}

}  // namespace
}  // namespace wbc::inject
