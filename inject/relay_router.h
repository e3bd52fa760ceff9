#pragma once
// The relay's routing without the network: which channels it listens to on
// each bus, what becomes of a message heard on one (forwarded to the other
// bus, dropped, or ignored), and the counts per channel for the summary.
//
// A channel is routed from one side only (RelayOptions refuses a channel in
// both directions), and a message is forwarded only from the side its
// channel is routed from: what the relay published on a bus, heard there
// again, is ignored rather than sent back.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "inject/drop_decision.h"
#include "inject/relay_options.h"

namespace wbc::inject {

enum class Side { kRobot, kController };

// "robot" / "controller".
const char* SideName(Side side);

enum class Verdict {
  kForward,  // publish it on the other bus
  kDrop,     // a drop channel's message the dice chose: counted, not sent
  kIgnore,   // not routed from this side: neither sent nor counted
};

struct ChannelCounts {
  std::string channel;  // full name, prefix included
  Side from = Side::kRobot;
  std::uint64_t forwarded = 0;  // published on the other bus
  std::uint64_t dropped = 0;
  std::uint64_t failed = 0;  // forwarded, but the publish failed
};

class RelayRouter {
 public:
  explicit RelayRouter(const RelayOptions& options);

  // The channels (full names) to subscribe to on `side`'s bus.
  std::vector<std::string> Listened(Side side) const;

  // A message heard on the bus of `from` on `channel`: counts it and says
  // what to do with it. No allocation.
  Verdict Route(Side from, const std::string& channel);

  // A forwarded message whose publish failed (counted as failed too).
  void PublishFailed(const std::string& channel);

  const std::vector<ChannelCounts>& counts() const { return counts_; }

  // One line per channel, "wbc-relay: WBC_STATE robot->controller
  // forwarded=N dropped=M failed=F dropped_fraction=0.100" (the fraction of
  // the messages heard), then a total line.
  std::string Summary() const;

 private:
  std::vector<ChannelCounts> counts_;
  std::vector<std::optional<DropDecision>> drops_;  // parallel to counts_
};

}  // namespace wbc::inject
