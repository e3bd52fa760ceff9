// wbc-relay as a process between two UDP multicast buses on this host
// (ports 7797 and 7798): the command line, the forwarding and the drops,
// the summary at SIGTERM.

#include <signal.h>

#include <chrono>
#include <string>
#include <thread>

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include "tests/support/child.h"
#include "tests/support/program_run.h"

namespace wbc::inject {
namespace {

const std::string kRelay = WBC_RELAY_EXE;
const std::string kRobotUrl = "udpm://239.255.76.67:7797?ttl=0";
const std::string kControllerUrl = "udpm://239.255.76.67:7798?ttl=0";

struct Counter {
  int count = 0;
  void OnMessage(const lcm::ReceiveBuffer*, const std::string&) { ++count; }
};

// The summary line of `channel` in the relay's stdout ("" if none).
std::string SummaryLine(const std::string& out, const std::string& channel) {
  const auto at = out.find("wbc-relay: " + channel + " ");
  return at == std::string::npos ? "" : out.substr(at, out.find('\n', at) - at);
}

TEST_CASE("wbc-relay: --help, bad usage, a URL that cannot be opened", "[inject][relay][process]") {
  const auto help = test::RunProgram({kRelay, "--help"});
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("usage: wbc-relay --robot-url"));
  CHECK_THAT(help.out, Catch::Contains("Exit status"));
  test::CheckUsageErrors(
      kRelay,
      {{{}, "--robot-url: required"},
       {{"--robot-url", kRobotUrl, "--controller-url", kRobotUrl}, "name the same bus"},
       {{"--robot-url", kRobotUrl, "--controller-url", kControllerUrl, "--drop", "2"},
        "--drop: expected a fraction in [0, 1]"},
       {{"--robot-url", kRobotUrl, "--controller-url", kControllerUrl, "--bogus"},
        "unknown option '--bogus'"}},
      true);
  const auto bad_url =
      test::RunProgram({kRelay, "--robot-url", "nosuch://", "--controller-url", kControllerUrl});
  CHECK(bad_url.exit_code == 1);
  CHECK_THAT(bad_url.err, Catch::Contains("cannot open LCM at 'nosuch://'"));
}

TEST_CASE("wbc-relay: forwards, drops about the fraction asked, sums up at SIGTERM",
          "[inject][relay][process]") {
  lcm::LCM robot(kRobotUrl), controller(kControllerUrl);
  REQUIRE(robot.good());
  REQUIRE(controller.good());
  Counter states, commands, statuses, echoed;
  controller.subscribe("WBC_STATE", &Counter::OnMessage, &states);
  robot.subscribe("WBC_COMMAND", &Counter::OnMessage, &commands);
  robot.subscribe("WBC_STATUS", &Counter::OnMessage, &statuses);
  test::Child relay({kRelay, "--robot-url", kRobotUrl, "--controller-url", kControllerUrl,
                     "--drop", "0.2", "--seed", "3"},
                    "/tmp/wbc_relay_process_test");
  REQUIRE(relay.started());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // it subscribes
  constexpr int kMessages = 1000;
  auto handle = [&](int ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < end) {
      robot.handleTimeout(1);
      controller.handleTimeout(1);
    }
  };
  const std::string payload(600, 'x');
  for (int i = 0; i < kMessages; ++i) {
    robot.publish("WBC_STATE", payload.data(), payload.size());
    controller.publish("WBC_COMMAND", payload.data(), payload.size());
    controller.publish("WBC_STATUS", payload.data(), payload.size());
    handle(1);
  }
  handle(500);
  relay.Signal(SIGTERM);
  REQUIRE(relay.WaitFor(5.0));
  CHECK(relay.exit_code() == 0);
  const std::string out = relay.Out();
  INFO(out << relay.Err());
  // Over loopback nothing is lost; the dice take about 20 % (sd 1.3 %).
  const std::string state_line = SummaryLine(out, "WBC_STATE");
  const long long state_dropped = test::SummaryField(state_line, "dropped");
  CHECK(test::SummaryField(state_line, "forwarded") + state_dropped == kMessages);
  CHECK(state_dropped > 130);
  CHECK(state_dropped < 270);
  CHECK(states.count == kMessages - state_dropped);
  const std::string command_line = SummaryLine(out, "WBC_COMMAND");
  CHECK(commands.count == test::SummaryField(command_line, "forwarded"));
  CHECK(test::SummaryField(command_line, "dropped") > 130);
  CHECK(statuses.count == kMessages);
  CHECK(test::SummaryField(SummaryLine(out, "WBC_STATUS"), "dropped") == 0);
  CHECK_THAT(out, Catch::Contains("wbc-relay: total forwarded="));
}

}  // namespace
}  // namespace wbc::inject
