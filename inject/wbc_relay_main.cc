// wbc-relay: forwards the wbc channels between the robot side's LCM bus and
// the controller side's, dropping a fraction of some at random: a lossy
// link between wbc-sim (or wbc-hwbridge) and wbcd, for the fault tests
// (tests/inject/). `wbc-relay --help` has the options; inject/relay.h the
// forwarding, inject/relay_router.h the routing and the counts.

#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "inject/relay.h"
#include "inject/relay_options.h"
#include "inject/relay_router.h"
#include "lcmtypes/lcm_url.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "nothing" : text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wbc::inject;
  RelayOptions options;
  try {
    options = ParseRelayOptions(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "wbc-relay: %s\n%s", e.what(), RelayUsage().c_str());
    return 2;
  }
  if (options.help) {
    std::fputs(RelayUsage().c_str(), stdout);
    return 0;
  }
  lcm::LCM robot(wbc::lcmtypes::WithReceiveBuffer(options.robot_url));
  lcm::LCM controller(wbc::lcmtypes::WithReceiveBuffer(options.controller_url));
  for (const auto& [bus, url] : {std::pair{&robot, options.robot_url},
                                 std::pair{&controller, options.controller_url}}) {
    if (!bus->good()) {
      std::fprintf(stderr, "wbc-relay: cannot open LCM at '%s'\n", url.c_str());
      return 1;
    }
  }
  RelayRouter router(options);
  Relay relay(&robot, &controller, &router);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::string dropping = "dropping nothing";
  if (options.drop > 0.0) {
    std::vector<std::string> dropped;
    for (const std::string& suffix : options.drop_channels)
      dropped.push_back(options.channel_prefix + suffix);
    char fraction[32];
    std::snprintf(fraction, sizeof fraction, "%g", options.drop);
    dropping = std::string("dropping ") + fraction + " of " + Join(dropped) + " (seed " +
               std::to_string(options.seed) + ")";
  }
  std::fprintf(stderr, "wbc-relay: robot %s -> controller %s: %s; controller -> robot: %s; %s\n",
               options.robot_url.c_str(), options.controller_url.c_str(),
               Join(router.Listened(Side::kRobot)).c_str(),
               Join(router.Listened(Side::kController)).c_str(), dropping.c_str());
  int status = 0;
  while (!g_stop) {
    if (relay.Pump(100) < 0) {
      std::fprintf(stderr, "wbc-relay: LCM receive failed\n");
      status = 1;
      break;
    }
  }
  std::fputs(router.Summary().c_str(), stdout);
  return status;
}
