#pragma once
// The relay's pump: subscribes on each bus to the channels the router
// routes from it and publishes what it forwards on the other bus, as it
// arrived (the bytes are not decoded). Messages are forwarded from inside
// LCM's handler, one at a time, and never queued here, so the relay's
// memory is bounded by LCM's own receive buffers whatever the traffic.
// Single-threaded: Pump() is called from one thread.

#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "inject/relay_router.h"

namespace wbc::inject {

class Relay {
 public:
  // Subscribes on both buses. The LCM objects and the router must outlive
  // the relay.
  Relay(lcm::LCM* robot, lcm::LCM* controller, RelayRouter* router);
  ~Relay();
  Relay(const Relay&) = delete;
  Relay& operator=(const Relay&) = delete;

  // Waits up to timeout_ms for either bus, then handles what has arrived on
  // both (at most a bounded batch per bus, so one side cannot starve the
  // other). Returns the number of messages handled, or -1 when a receive
  // failed.
  int Pump(int timeout_ms);

 private:
  // The LCM handler of one bus.
  struct Inbound {
    Relay* relay;
    Side from;
    void OnMessage(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  };
  lcm::LCM* Bus(Side side) const { return side == Side::kRobot ? robot_ : controller_; }

  lcm::LCM* robot_;
  lcm::LCM* controller_;
  RelayRouter* router_;
  Inbound from_robot_{this, Side::kRobot};
  Inbound from_controller_{this, Side::kController};
  std::vector<lcm::Subscription*> subscriptions_[2];  // per side, to unsubscribe
};

}  // namespace wbc::inject
