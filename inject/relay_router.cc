#include "inject/relay_router.h"

#include <algorithm>
#include <cstdio>

namespace wbc::inject {

const char* SideName(Side side) { return side == Side::kRobot ? "robot" : "controller"; }

RelayRouter::RelayRouter(const RelayOptions& options) {
  auto add = [&](const std::vector<std::string>& suffixes, Side from) {
    for (const std::string& suffix : suffixes) {
      ChannelCounts counts;
      counts.channel = options.channel_prefix + suffix;
      counts.from = from;
      const bool droppable = std::find(options.drop_channels.begin(), options.drop_channels.end(),
                                       suffix) != options.drop_channels.end();
      // The stream is the channel's place in the routing table, which the
      // options fix: the same command line gives every channel the same draws.
      if (droppable && options.drop > 0.0)
        drops_.emplace_back(DropDecision(options.drop, options.seed, counts_.size()));
      else
        drops_.emplace_back(std::nullopt);
      counts_.push_back(counts);
    }
  };
  add(options.to_controller, Side::kRobot);
  add(options.to_robot, Side::kController);
}

std::vector<std::string> RelayRouter::Listened(Side side) const {
  std::vector<std::string> channels;
  for (const ChannelCounts& c : counts_)
    if (c.from == side) channels.push_back(c.channel);
  return channels;
}

Verdict RelayRouter::Route(Side from, const std::string& channel) {
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    ChannelCounts& c = counts_[i];
    if (c.from != from || c.channel != channel) continue;
    if (drops_[i] && drops_[i]->Drop()) {
      ++c.dropped;
      return Verdict::kDrop;
    }
    ++c.forwarded;
    return Verdict::kForward;
  }
  return Verdict::kIgnore;
}

void RelayRouter::PublishFailed(const std::string& channel) {
  for (ChannelCounts& c : counts_)
    if (c.channel == channel) ++c.failed;
}

std::string RelayRouter::Summary() const {
  std::string text;
  char line[256];
  std::uint64_t forwarded = 0, dropped = 0, failed = 0;
  for (const ChannelCounts& c : counts_) {
    const std::uint64_t heard = c.forwarded + c.dropped;
    std::snprintf(line, sizeof line,
                  "wbc-relay: %s %s->%s forwarded=%llu dropped=%llu failed=%llu "
                  "dropped_fraction=%.3f\n",
                  c.channel.c_str(), SideName(c.from),
                  SideName(c.from == Side::kRobot ? Side::kController : Side::kRobot),
                  static_cast<unsigned long long>(c.forwarded),
                  static_cast<unsigned long long>(c.dropped),
                  static_cast<unsigned long long>(c.failed),
                  heard > 0 ? static_cast<double>(c.dropped) / heard : 0.0);
    text += line;
    forwarded += c.forwarded;
    dropped += c.dropped;
    failed += c.failed;
  }
  std::snprintf(line, sizeof line, "wbc-relay: total forwarded=%llu dropped=%llu failed=%llu\n",
                static_cast<unsigned long long>(forwarded),
                static_cast<unsigned long long>(dropped), static_cast<unsigned long long>(failed));
  return text + line;
}

}  // namespace wbc::inject
