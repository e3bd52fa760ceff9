// RobotBus's session: the one configured, or drawn at random (never 0), in
// every state it publishes.

#include "supervisor/robot_bus.h"

#include <catch2/catch.hpp>

#include "tests/supervisor/three_joints.h"

namespace wbc::supervisor {
namespace {

RobotBusConfig Config(int64_t session) {
  RobotBusConfig c;
  c.program = "robot_bus_test";
  c.channel_prefix = "TEST_";
  c.joint_names = test::kThreeJointNames;
  c.supervisor = test::ThreeJointConfig();
  c.session = session;
  return c;
}

TEST_CASE("RobotBus: the configured session goes into every state", "[supervisor]") {
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  RobotBus bus(&lcm, Config(0x1234));
  CHECK(bus.session() == 0x1234);
  const double q[3] = {0.1, 0.2, 0.3};
  wbc::robot_state_t state{};
  state.base_orientation[0] = 1.0;
  bus.BeginPeriod(0, q, state);
  CHECK(state.session == 0x1234);
}

TEST_CASE("RobotBus: without one, the session is drawn and not 0", "[supervisor]") {
  lcm::LCM lcm("memq://");
  RobotBus a(&lcm, Config(0)), b(&lcm, Config(0));
  CHECK(a.session() != 0);
  CHECK(a.session() != b.session());
}

}  // namespace
}  // namespace wbc::supervisor
