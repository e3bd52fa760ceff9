#include "inject/relay_router.h"

#include <algorithm>

#include <catch2/catch.hpp>

#include "inject/drop_decision.h"

namespace wbc::inject {
namespace {

RelayOptions Options(double drop = 0.0, std::uint64_t seed = 1) {
  RelayOptions o;
  o.robot_url = "memq://";
  o.controller_url = "udpm://239.255.76.67:7799";
  o.drop = drop;
  o.seed = seed;
  return o;
}

std::vector<bool> Draws(DropDecision d, int n) {
  std::vector<bool> draws;
  for (int i = 0; i < n; ++i) draws.push_back(d.Drop());
  return draws;
}

TEST_CASE("Drop decision: 0 never, 1 always, a fraction about as often", "[inject][relay]") {
  CHECK(Draws(DropDecision(0.0, 1, 0), 1000) == std::vector<bool>(1000, false));
  CHECK(Draws(DropDecision(1.0, 1, 0), 1000) == std::vector<bool>(1000, true));
  const std::vector<bool> draws = Draws(DropDecision(0.1, 7, 0), 100000);
  const long dropped = std::count(draws.begin(), draws.end(), true);
  // Binomial(100000, 0.1): sd 95; 5 sd either side.
  CHECK(dropped > 10000 - 475);
  CHECK(dropped < 10000 + 475);
}

TEST_CASE("Drop decision: the same seed and stream, the same draws", "[inject][relay]") {
  CHECK(Draws(DropDecision(0.5, 3, 0), 200) == Draws(DropDecision(0.5, 3, 0), 200));
  CHECK(Draws(DropDecision(0.5, 3, 0), 200) != Draws(DropDecision(0.5, 4, 0), 200));
  CHECK(Draws(DropDecision(0.5, 3, 0), 200) != Draws(DropDecision(0.5, 3, 1), 200));
}

TEST_CASE("Router: each direction listens to its own channels", "[inject][relay]") {
  const RelayRouter router(Options());
  CHECK(router.Listened(Side::kRobot) == std::vector<std::string>{"WBC_STATE", "WBC_REFERENCE"});
  CHECK(router.Listened(Side::kController) ==
        std::vector<std::string>{"WBC_COMMAND", "WBC_STATUS", "WBC_PLAN"});
}

TEST_CASE("Router: forwards from the channel's side only, ignores the rest", "[inject][relay]") {
  RelayRouter router(Options());
  CHECK(router.Route(Side::kRobot, "WBC_STATE") == Verdict::kForward);
  CHECK(router.Route(Side::kController, "WBC_COMMAND") == Verdict::kForward);
  CHECK(router.Route(Side::kController, "WBC_STATUS") == Verdict::kForward);
  // What the relay itself published on the other bus, heard there again.
  CHECK(router.Route(Side::kController, "WBC_STATE") == Verdict::kIgnore);
  CHECK(router.Route(Side::kRobot, "WBC_COMMAND") == Verdict::kIgnore);
  // Not routed at all (the e-stop stays on its bus), nor another prefix.
  CHECK(router.Route(Side::kRobot, "WBC_ESTOP") == Verdict::kIgnore);
  CHECK(router.Route(Side::kRobot, "X_STATE") == Verdict::kIgnore);
  const auto& counts = router.counts();
  REQUIRE(counts.size() == 5);
  CHECK(counts[0].channel == "WBC_STATE");
  CHECK(counts[0].forwarded == 1);
  CHECK(counts[2].channel == "WBC_COMMAND");
  CHECK(counts[2].forwarded == 1);
  CHECK(counts[4].channel == "WBC_PLAN");
  CHECK(counts[4].forwarded == 0);
}

TEST_CASE("Router: drops from the drop channels only, as their decisions say",
          "[inject][relay]") {
  RelayRouter router(Options(0.1, 5));
  // The drop channels in the routing table's order: STATE (0), COMMAND (2).
  DropDecision state(0.1, 5, 0), command(0.1, 5, 2);
  long state_dropped = 0, command_dropped = 0;
  for (int i = 0; i < 5000; ++i) {
    const bool drop_state = state.Drop(), drop_command = command.Drop();
    // Interleaved with other channels: each channel's fate is its own.
    CHECK(router.Route(Side::kController, "WBC_STATUS") == Verdict::kForward);
    CHECK(router.Route(Side::kRobot, "WBC_STATE") ==
          (drop_state ? Verdict::kDrop : Verdict::kForward));
    CHECK(router.Route(Side::kRobot, "WBC_REFERENCE") == Verdict::kForward);
    CHECK(router.Route(Side::kController, "WBC_COMMAND") ==
          (drop_command ? Verdict::kDrop : Verdict::kForward));
    state_dropped += drop_state;
    command_dropped += drop_command;
  }
  const auto& counts = router.counts();
  CHECK(counts[0].dropped == static_cast<std::uint64_t>(state_dropped));
  CHECK(counts[0].forwarded == static_cast<std::uint64_t>(5000 - state_dropped));
  CHECK(counts[1].dropped == 0);
  CHECK(counts[3].dropped == 0);
  CHECK(counts[2].dropped == static_cast<std::uint64_t>(command_dropped));
  CHECK(state_dropped > 400);
  CHECK(state_dropped < 600);
}

TEST_CASE("Router: the summary, a line per channel and a total", "[inject][relay]") {
  RelayRouter router(Options(1.0));
  router.Route(Side::kRobot, "WBC_STATE");
  router.Route(Side::kRobot, "WBC_REFERENCE");
  router.Route(Side::kController, "WBC_STATUS");
  router.PublishFailed("WBC_STATUS");
  CHECK(router.Summary() ==
        "wbc-relay: WBC_STATE robot->controller forwarded=0 dropped=1 failed=0 "
        "dropped_fraction=1.000\n"
        "wbc-relay: WBC_REFERENCE robot->controller forwarded=1 dropped=0 failed=0 "
        "dropped_fraction=0.000\n"
        "wbc-relay: WBC_COMMAND controller->robot forwarded=0 dropped=0 failed=0 "
        "dropped_fraction=0.000\n"
        "wbc-relay: WBC_STATUS controller->robot forwarded=1 dropped=0 failed=1 "
        "dropped_fraction=0.000\n"
        "wbc-relay: WBC_PLAN controller->robot forwarded=0 dropped=0 failed=0 "
        "dropped_fraction=0.000\n"
        "wbc-relay: total forwarded=2 dropped=1 failed=1\n");
}

}  // namespace
}  // namespace wbc::inject
