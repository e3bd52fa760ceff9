#include "inject/relay.h"

#include <poll.h>

#include <cerrno>

namespace wbc::inject {
namespace {

// Messages handled per bus per Pump: about 100 ms of 1 kHz traffic on three
// channels, then the other bus gets its turn.
constexpr int kBatch = 300;

}  // namespace

Relay::Relay(lcm::LCM* robot, lcm::LCM* controller, RelayRouter* router)
    : robot_(robot), controller_(controller), router_(router) {
  for (Inbound* in : {&from_robot_, &from_controller_})
    for (const std::string& channel : router_->Listened(in->from))
      subscriptions_[static_cast<int>(in->from)].push_back(
          Bus(in->from)->subscribe(channel, &Inbound::OnMessage, in));
}

Relay::~Relay() {
  for (Side side : {Side::kRobot, Side::kController})
    for (lcm::Subscription* s : subscriptions_[static_cast<int>(side)]) Bus(side)->unsubscribe(s);
}

void Relay::Inbound::OnMessage(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
  if (relay->router_->Route(from, channel) != Verdict::kForward) return;
  lcm::LCM* to = relay->Bus(from == Side::kRobot ? Side::kController : Side::kRobot);
  if (to->publish(channel, buffer->data, buffer->data_size) != 0)
    relay->router_->PublishFailed(channel);
}

int Relay::Pump(int timeout_ms) {
  pollfd fds[2] = {{robot_->getFileno(), POLLIN, 0}, {controller_->getFileno(), POLLIN, 0}};
  if (::poll(fds, 2, timeout_ms) < 0) return errno == EINTR ? 0 : -1;  // a signal: the caller looks
  int handled = 0;
  lcm::LCM* buses[2] = {robot_, controller_};
  for (int i = 0; i < 2; ++i) {
    if (!(fds[i].revents & POLLIN)) continue;
    for (int n = 0; n < kBatch; ++n) {
      const int rc = buses[i]->handleTimeout(0);
      if (rc < 0) return -1;
      if (rc == 0) break;
      ++handled;
    }
  }
  return handled;
}

}  // namespace wbc::inject
