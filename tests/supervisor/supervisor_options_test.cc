// The supervisor's shared options: parsed values, refused values, and the
// configuration they make for COMAN.

#include "supervisor/supervisor_options.h"

#include <catch2/catch.hpp>

#include <cstring>

#include "tests/support/bus_fixtures.h"
#include "tests/support/key_file.h"

namespace wbc::supervisor {
namespace {

SupervisorOptions Parse(const std::vector<std::string>& args) {
  SupervisorOptions o;
  for (model::ArgumentCursor a(args); a.Next();)
    if (!ParseSupervisorOption(a, &o)) a.Unknown();
  return o;
}

TEST_CASE("supervisor options: values, bounds and per-joint torque limits", "[supervisor]") {
  const SupervisorOptions o =
      Parse({"--command-expiry-ms=20", "--kp-max", "800", "--kd-max", "30", "--tau-ff-fraction",
             "0.5", "--torque-limit", "LKneeSag=20", "--torque-limit=RKneeSag=25.5"});
  CHECK(o.command_expiry_ms == 20.0);
  CHECK(o.kp_max == 800.0);
  CHECK(o.kd_max == 30.0);
  REQUIRE(o.torque_limits.size() == 2);
  CHECK(o.torque_limits[1] == std::make_pair(std::string("RKneeSag"), 25.5));

  const auto robot = model::LoadRobotDescription(test::UrdfPath());
  const std::vector<double> home(robot.joints.size(), 0.0);
  const SupervisorConfig c = MakeSupervisorConfig(o, robot, home, 0.001);
  CHECK(c.expiry_us == 20000);
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const auto& joint = robot.joints[j];
    const double limit = joint.name == "LKneeSag" ? 20.0 : joint.name == "RKneeSag" ? 25.5
                                                                                      : joint.limits.effort;
    CHECK(c.tau_limit[j] == limit);
    CHECK(c.tau_ff_max[j] == 0.5 * joint.limits.effort);
    CHECK(c.kp_max[j] == 800.0);
    CHECK(c.default_kp[j] == (joint.limits.effort > 10.0 ? 300.0 : 20.0));
    CHECK(c.q_max[j] == joint.limits.upper);
  }
  CHECK_NOTHROW(CommandSupervisor(c));
}

TEST_CASE("supervisor options: bad values are refused with the option's name", "[supervisor]") {
  using model::UsageError;
  CHECK_THROWS_WITH(Parse({"--torque-limit", "LKneeSag"}), Catch::Contains("JOINT=NM"));
  CHECK_THROWS_WITH(Parse({"--torque-limit", "LKneeSag=-1"}), Catch::Contains("NM > 0"));
  CHECK_THROWS_WITH(Parse({"--torque-limit", "=5"}), Catch::Contains("--torque-limit"));
  CHECK_THROWS_WITH(Parse({"--kp-max", "x"}), Catch::Contains("--kp-max: expected a number"));
  CHECK_THROWS_WITH(Parse({"--fall-tilt-deg", "200"}), Catch::Contains("(0, 180]"));
  CHECK_THROWS_WITH(Parse({"--damp-after-ms", "5"}), Catch::Contains("is gone"));
  CHECK_THROWS_AS(Parse({"--command-expiry-ms"}), UsageError);
  const auto robot = model::LoadRobotDescription(test::UrdfPath());
  SupervisorOptions o;
  o.torque_limits = {{"Knee", 5.0}};
  CHECK_THROWS_WITH(MakeSupervisorConfig(o, robot, std::vector<double>(robot.joints.size()), 0.001),
                    Catch::Contains("no joint 'Knee'"));
}

TEST_CASE("supervisor options: --key reads the key, which the configuration carries",
          "[supervisor][auth]") {
  CHECK_FALSE(Parse({}).key.has_value());
  const test::KeyFile file("options", test::RawKey());
  const SupervisorOptions o = Parse({"--key", file.path()});
  REQUIRE(o.key.has_value());
  CHECK(std::memcmp(o.key->data(), test::RawKey().data(), CommandKey::kSize) == 0);
  const auto robot = model::LoadRobotDescription(test::UrdfPath());
  const SupervisorConfig c =
      MakeSupervisorConfig(o, robot, std::vector<double>(robot.joints.size()), 0.001);
  REQUIRE(c.command_key.has_value());
  CHECK(std::memcmp(c.command_key->data(), o.key->data(), CommandKey::kSize) == 0);
}

TEST_CASE("supervisor options: a bad --key file is a usage error with its reason",
          "[supervisor][auth]") {
  const test::KeyFile short_key("short", "abc");
  const test::KeyFile open_key("open", test::RawKey(), 0644);
  CHECK_THROWS_AS(Parse({"--key", short_key.path()}), model::UsageError);
  CHECK_THROWS_WITH(Parse({"--key", short_key.path()}), Catch::Contains("--key: key file '") &&
                                                          Catch::Contains("3 bytes"));
  CHECK_THROWS_WITH(Parse({"--key=" + open_key.path()}), Catch::Contains("chmod 600"));
  CHECK_THROWS_WITH(Parse({"--key"}), Catch::Contains("--key: expects a value"));
}

}  // namespace
}  // namespace wbc::supervisor
