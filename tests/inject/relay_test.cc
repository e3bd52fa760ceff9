// The relay's pump between two in-process buses (memq://, each LCM object a
// bus of its own): what it forwards arrives unchanged on the other bus, and
// nothing it published comes back.

#include "inject/relay.h"

#include <map>

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

namespace wbc::inject {
namespace {

// Every message heard on one bus's channels, by channel.
struct Heard {
  std::map<std::string, std::vector<std::string>> messages;
  void OnMessage(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    messages[channel].emplace_back(static_cast<const char*>(buffer->data), buffer->data_size);
  }
  std::size_t Count(const std::string& channel) const {
    const auto it = messages.find(channel);
    return it == messages.end() ? 0 : it->second.size();
  }
};

struct Buses {
  lcm::LCM robot{"memq://"};
  lcm::LCM controller{"memq://"};
  Heard on_robot, on_controller;
  Buses() {
    REQUIRE(robot.good());
    REQUIRE(controller.good());
    for (const char* channel : {"WBC_STATE", "WBC_COMMAND", "WBC_STATUS", "WBC_ESTOP"}) {
      robot.subscribe(channel, &Heard::OnMessage, &on_robot);
      controller.subscribe(channel, &Heard::OnMessage, &on_controller);
    }
  }
  void Pump(Relay* relay) {
    for (int i = 0; i < 5; ++i) relay->Pump(0);
  }
};

RelayOptions Options(double drop = 0.0) {
  RelayOptions o;
  o.robot_url = "memq://";
  o.controller_url = "memq://?controller";  // another bus in the options' eyes
  o.drop = drop;
  return o;
}

TEST_CASE("Relay: forwards each direction's channels unchanged, once", "[inject][relay]") {
  Buses buses;
  RelayRouter router(Options());
  Relay relay(&buses.robot, &buses.controller, &router);
  const std::string state = std::string("state\0bytes", 11);
  buses.robot.publish("WBC_STATE", state.data(), state.size());
  buses.controller.publish("WBC_COMMAND", "command", 7);
  buses.controller.publish("WBC_STATUS", "status", 6);
  buses.Pump(&relay);
  REQUIRE(buses.on_controller.Count("WBC_STATE") == 1);
  CHECK(buses.on_controller.messages["WBC_STATE"][0] == state);
  REQUIRE(buses.on_robot.Count("WBC_COMMAND") == 1);
  CHECK(buses.on_robot.messages["WBC_COMMAND"][0] == "command");
  CHECK(buses.on_robot.Count("WBC_STATUS") == 1);
  // Each where it was published, once, and not back again: no echo.
  CHECK(buses.on_robot.Count("WBC_STATE") == 1);
  CHECK(buses.on_controller.Count("WBC_COMMAND") == 1);
  CHECK(buses.on_controller.Count("WBC_STATUS") == 1);
  CHECK(router.counts()[0].forwarded == 1);
  CHECK(router.counts()[2].forwarded == 1);
}

TEST_CASE("Relay: a channel not routed stays on its bus", "[inject][relay]") {
  Buses buses;
  RelayRouter router(Options());
  Relay relay(&buses.robot, &buses.controller, &router);
  buses.robot.publish("WBC_ESTOP", "stop", 4);
  // A command on the robot's bus (someone else's) does not go to wbcd's.
  buses.robot.publish("WBC_COMMAND", "foreign", 7);
  buses.Pump(&relay);
  CHECK(buses.on_controller.Count("WBC_ESTOP") == 0);
  CHECK(buses.on_controller.Count("WBC_COMMAND") == 0);
  CHECK(router.counts()[2].forwarded == 0);
}

TEST_CASE("Relay: a dropped message never reaches the other bus", "[inject][relay]") {
  Buses buses;
  RelayRouter router(Options(1.0));
  Relay relay(&buses.robot, &buses.controller, &router);
  for (int i = 0; i < 10; ++i) {
    buses.robot.publish("WBC_STATE", "s", 1);
    buses.controller.publish("WBC_COMMAND", "c", 1);
    buses.controller.publish("WBC_STATUS", "t", 1);
  }
  buses.Pump(&relay);
  CHECK(buses.on_controller.Count("WBC_STATE") == 0);
  CHECK(buses.on_robot.Count("WBC_COMMAND") == 0);
  CHECK(buses.on_robot.Count("WBC_STATUS") == 10);  // not a drop channel
  CHECK(router.counts()[0].dropped == 10);
  CHECK(router.counts()[2].dropped == 10);
}

TEST_CASE("Relay: a pump with nothing to do returns at its timeout", "[inject][relay]") {
  Buses buses;
  RelayRouter router(Options());
  Relay relay(&buses.robot, &buses.controller, &router);
  CHECK(relay.Pump(10) == 0);
}

}  // namespace
}  // namespace wbc::inject
