// wbc-ctl's command line (ctl/ctl_command.h): global options before the
// command, each command's arguments and options, the defaults, and the
// usage errors (one line each; wbc-ctl exits 2 on them).

#include "ctl/ctl_command.h"

#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "model/command_line.h"

namespace wbc::ctl {
namespace {

using R = wbc::task_reference_t;

CommandLine Parse(const std::vector<std::string>& args) { return ParseCommandLine(args); }

// The UsageError's message for a bad command line ("" when it parses).
std::string Error(const std::vector<std::string>& args) {
  try {
    ParseCommandLine(args);
  } catch (const model::UsageError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("move: the task, the displacement, the defaults and its options", "[ctl]") {
  const CommandLine a = Parse({"move", "left_wrist", "0", "0", "-0.1"});
  CHECK(a.command.kind == CommandKind::kMove);
  CHECK(a.command.target == "left_wrist");
  CHECK(a.command.xyz[0] == 0.0);
  CHECK(a.command.xyz[2] == -0.1);  // "-0.1" is a number, not an option
  CHECK(a.command.duration_s == 1.0);
  CHECK(a.command.profile == R::PROFILE_MINIMUM_JERK);
  CHECK(a.options.lcm_url == "udpm://239.255.76.67:7667?ttl=0");
  CHECK(a.options.prefix == "WBC_");
  CHECK(a.options.timeout_s == 2.0);
  CHECK(a.options.stack.empty());  // the program's default
  CHECK_FALSE(a.options.help);

  // Options anywhere after the command, as --name value or --name=value.
  const CommandLine b =
      Parse({"move", "right_wrist", "--duration", "2.5", "0.01", "-2e-2", "0", "--profile=linear"});
  CHECK(b.command.target == "right_wrist");
  CHECK(b.command.xyz[0] == 0.01);
  CHECK(b.command.xyz[1] == -0.02);
  CHECK(b.command.duration_s == 2.5);
  CHECK(b.command.profile == R::PROFILE_LINEAR);
  CHECK(SendsReference(b.command.kind));
}

TEST_CASE("the global options come before the command", "[ctl]") {
  const CommandLine a = Parse({"--lcm-url", "udpm://239.255.76.67:7780?ttl=0", "--channel-prefix=X_",
                               "--timeout", "0.5", "--stack", "my.yaml", "--urdf", "r.urdf",
                               "--srdf=r.srdf", "--mjcf", "r.xml", "--key", "wbc.key", "status", "--once"});
  CHECK(a.options.key == "wbc.key");
  CHECK(a.options.lcm_url == "udpm://239.255.76.67:7780?ttl=0");
  CHECK(a.options.prefix == "X_");
  CHECK(a.options.timeout_s == 0.5);
  CHECK(a.options.stack == "my.yaml");
  CHECK(a.options.urdf == "r.urdf");
  CHECK(a.options.srdf == "r.srdf");
  CHECK(a.options.mjcf == "r.xml");
  CHECK(a.command.kind == CommandKind::kStatus);
  CHECK(a.command.once);
  CHECK_FALSE(SendsReference(a.command.kind));
  CHECK_FALSE(Parse({"status"}).command.once);
}

TEST_CASE("pose, posture, activate, limit, gains, estop and reset", "[ctl]") {
  const Command pose = Parse({"pose", "left_wrist", "0.3", "0.2", "0.9"}).command;
  CHECK(pose.kind == CommandKind::kPose);
  CHECK(pose.xyz[1] == 0.2);
  CHECK_FALSE(pose.has_orientation);
  const Command turned = Parse({"pose", "left_wrist", "0.3", "0.2", "0.9", "0.7071", "0", "0.7071", "0"}).command;
  REQUIRE(turned.has_orientation);
  CHECK(std::hypot(turned.wxyz[0], turned.wxyz[2]) == Approx(1.0).epsilon(1e-12));  // normalised
  CHECK(turned.wxyz[0] == Approx(std::sqrt(0.5)));

  const Command posture = Parse({"posture", "postural", "LWrj2=0.3", "RElbj=-1e-1"}).command;
  CHECK(posture.kind == CommandKind::kPosture);
  CHECK(posture.target == "postural");
  REQUIRE(posture.values.size() == 2);
  CHECK(posture.values[0].name == "LWrj2");
  CHECK(posture.values[0].value == 0.3);
  CHECK(posture.values[1].value == -0.1);

  CHECK(Parse({"activate", "torque_limits", "off"}).command.active == false);
  const Command on = Parse({"activate", "com_xy", "on"}).command;
  CHECK(on.kind == CommandKind::kActivate);
  CHECK(on.target == "com_xy");
  CHECK(on.active);

  const Command limit = Parse({"limit", "legs=15", "LKneeSag=12.5"}).command;
  CHECK(limit.kind == CommandKind::kLimit);
  CHECK(limit.target.empty());  // the stack file's constraint
  REQUIRE(limit.values.size() == 2);
  CHECK(limit.values[0].name == "legs");
  CHECK(limit.values[1].value == 12.5);
  const Command named = Parse({"limit", "torque_limits", "arms=4"}).command;
  CHECK(named.target == "torque_limits");
  REQUIRE(named.values.size() == 1);

  const Command gains = Parse({"gains", "left_wrist", "0.1", "2"}).command;
  CHECK(gains.kind == CommandKind::kGains);
  CHECK(gains.lambda == 0.1);
  CHECK(gains.weight == 2.0);

  CHECK(Parse({"estop"}).command.reason == "wbc-ctl");
  CHECK(Parse({"estop", "the left hand is caught"}).command.reason == "the left hand is caught");
  CHECK(Parse({"reset"}).command.kind == CommandKind::kReset);
}

TEST_CASE("--help before or after the command", "[ctl]") {
  CHECK(Parse({"--help"}).options.help);
  CHECK(Parse({"-h"}).options.help);
  CHECK(Parse({"move", "--help"}).options.help);  // even without the arguments
  CHECK(Parse({"--timeout", "1", "status", "--help"}).options.help);
  CHECK_THAT(Error({"--help=1"}), Catch::Contains("takes no value"));
}

TEST_CASE("bad command lines are usage errors naming what is wrong", "[ctl]") {
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Case& c : {
           Case{{}, "a command is required: move, pose, posture, activate, limit, gains, estop, reset, status"},
           Case{{"--timeout", "1"}, "a command is required"},
           Case{{"jump"}, "unknown command 'jump'; commands are move, pose"},
           Case{{"--no-such", "status"}, "unknown option '--no-such'"},
           Case{{"--config", "a.yaml", "status"}, "--config is now --stack"},
           Case{{"--timeout", "0", "status"}, "--timeout: expected a number > 0"},
           Case{{"--timeout", "soon", "status"}, "--timeout: expected a finite number, got 'soon'"},
           Case{{"--lcm-url"}, "--lcm-url: expects a value"},
           Case{{"status", "--timeout", "1"}, "--timeout is a global option: give it before the command"},
           Case{{"move", "left_wrist", "0", "0"}, "move: expected TASK dx dy dz, got 3 arguments"},
           Case{{"move", "left_wrist", "0", "0", "nan"}, "move: dz: expected a finite number, got 'nan'"},
           Case{{"move", "left_wrist", "inf", "0", "0"}, "move: dx: expected a finite number, got 'inf'"},
           Case{{"move", "left_wrist", "0", "0", "0.1m"}, "expected a finite number, got '0.1m'"},
           Case{{"move", "left_wrist", "0", "0", "0", "--duration", "0"}, "--duration: expected a number > 0"},
           Case{{"move", "left_wrist", "0", "0", "0", "--duration"}, "--duration: expects a value"},
           Case{{"move", "left_wrist", "0", "0", "0", "--profile", "cubic"},
                "--profile: expected linear or minimum-jerk, got 'cubic'"},
           Case{{"move", "left_wrist", "0", "0", "0", "--once"}, "move: unknown option '--once'"},
           Case{{"pose", "left_wrist", "0", "0", "0", "1", "0"}, "pose: expected TASK x y z [qw qx qy qz]"},
           Case{{"pose", "left_wrist", "0", "0", "0", "1", "1", "0", "0"}, "expected a unit quaternion"},
           Case{{"posture", "postural"}, "posture: expected TASK JOINT=RAD..., got 1 argument"},
           Case{{"posture", "postural", "LWrj2"}, "posture: expected NAME=RAD, got 'LWrj2'"},
           Case{{"posture", "postural", "LWrj2=x"}, "posture: LWrj2: expected a finite number, got 'x'"},
           Case{{"posture", "postural", "=0.1"}, "expected NAME=RAD"},
           Case{{"activate", "com_xy", "yes"}, "activate: expected on or off, got 'yes'"},
           Case{{"activate", "com_xy"}, "activate: expected NAME on|off"},
           Case{{"limit"}, "limit: expected [CONSTRAINT] JOINT|GROUP=NM..."},
           Case{{"limit", "torque_limits"}, "limit: expected [CONSTRAINT] JOINT|GROUP=NM..."},
           Case{{"limit", "legs=0"}, "limit: legs: expected a torque limit > 0 N m, got 0"},
           Case{{"limit", "legs=-5"}, "expected a torque limit > 0 N m"},
           Case{{"gains", "left_wrist", "1.5", "1"}, "gains: LAMBDA: expected a number in (0, 1], got 1.5"},
           Case{{"gains", "left_wrist", "0.1", "0"}, "gains: WEIGHT: expected a number > 0, got 0"},
           Case{{"gains", "left_wrist", "0.1"}, "gains: expected TASK LAMBDA WEIGHT"},
           Case{{"estop", "a", "b"}, "estop: expected [REASON], got 2 arguments"},
           Case{{"reset", "now"}, "reset: expected no arguments, got 1 argument"},
           Case{{"status", "--once=1"}, "--once: takes no value"},
       }) {
    INFO(c.message);
    CHECK_THAT(Error(c.args), Catch::Contains(c.message));
  }
}

}  // namespace
}  // namespace wbc::ctl
