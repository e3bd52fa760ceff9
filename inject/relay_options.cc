#include "inject/relay_options.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

namespace wbc::inject {
namespace {

// The bus a URL names: provider and address, without the options after '?'
// (ttl, recv_buf_size), which do not make another bus.
std::string BusOf(const std::string& url) { return url.substr(0, url.find('?')); }

bool Contains(const std::vector<std::string>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

std::uint64_t ParseSeed(const std::string& option, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || end != text.c_str() + text.size() || errno == ERANGE)
    throw UsageError(option + ": expected an unsigned integer, got '" + text + "'");
  return value;
}

}  // namespace

std::vector<std::string> ParseChannelList(const std::string& option, const std::string& text) {
  std::vector<std::string> list;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    if (item.empty())
      throw UsageError(option + ": expected channel names (without the prefix) separated by "
                       "commas, got '" + text + "'");
    if (Contains(list, item)) throw UsageError(option + ": " + item + " is listed twice");
    list.push_back(item);
    if (comma == std::string::npos) return list;
    start = comma + 1;
  }
}

RelayOptions ParseRelayOptions(const std::vector<std::string>& args) {
  RelayOptions o;
  for (model::ArgumentCursor a(args); a.Next();) {
    const std::string& name = a.name();
    if (name == "--help" || name == "-h") {
      a.NoValue();
      o.help = true;
    } else if (name == "--robot-url") {
      o.robot_url = a.Value();
    } else if (name == "--controller-url") {
      o.controller_url = a.Value();
    } else if (name == "--channel-prefix") {
      o.channel_prefix = a.Value();
    } else if (name == "--to-controller") {
      o.to_controller = ParseChannelList(name, a.Value());
    } else if (name == "--to-robot") {
      o.to_robot = ParseChannelList(name, a.Value());
    } else if (name == "--drop") {
      o.drop = a.Number(0.0, true);
      if (o.drop > 1.0) throw UsageError("--drop: expected a fraction in [0, 1], got " +
                                         std::to_string(o.drop));
    } else if (name == "--drop-channels") {
      o.drop_channels = ParseChannelList(name, a.Value());
    } else if (name == "--seed") {
      o.seed = ParseSeed(name, a.Value());
    } else {
      a.Unknown();
    }
  }
  if (o.help) return o;
  if (o.robot_url.empty()) throw UsageError("--robot-url: required (the robot side's LCM URL)");
  if (o.controller_url.empty())
    throw UsageError("--controller-url: required (the controller side's LCM URL)");
  if (BusOf(o.robot_url) == BusOf(o.controller_url))
    throw UsageError("--robot-url and --controller-url name the same bus (" +
                     BusOf(o.robot_url) + "): the relay would hear what it forwards");
  for (const std::string& channel : o.to_controller)
    if (Contains(o.to_robot, channel))
      throw UsageError(channel + " is in both --to-controller and --to-robot: the relay "
                       "would hear what it forwards");
  for (const std::string& channel : o.drop_channels)
    if (!Contains(o.to_controller, channel) && !Contains(o.to_robot, channel))
      throw UsageError("--drop-channels: " + channel +
                       " is not forwarded (neither --to-controller nor --to-robot lists it)");
  return o;
}

std::string RelayUsage() {
  return "usage: wbc-relay --robot-url URL_A --controller-url URL_B [--channel-prefix P]\n"
         "                 [--drop FRACTION] [--drop-channels STATE,COMMAND] [--seed N]\n"
         "                 [--to-controller STATE,REFERENCE] [--to-robot COMMAND,STATUS,PLAN]\n"
         "Forwards LCM messages between two buses, as they are: the robot side's\n"
         "(wbc-sim or wbc-hwbridge, URL_A) and the controller side's (wbcd, URL_B),\n"
         "dropping a fraction of some channels' messages at random, to test the\n"
         "processes against a lossy link. Each direction has its own channels and\n"
         "none is in both, so nothing the relay publishes comes back to it.\n"
         "  --robot-url URL        the robot side's bus (required)\n"
         "  --controller-url URL   the controller side's bus (required; another\n"
         "                         address or port than URL_A)\n"
         "  --channel-prefix P     channel name prefix (default WBC_)\n"
         "  --to-controller LIST   channels forwarded A -> B, without the prefix\n"
         "                         (default STATE,REFERENCE: the client on the robot's side)\n"
         "  --to-robot LIST        channels forwarded B -> A (default COMMAND,STATUS,PLAN)\n"
         "  --drop FRACTION        drop this fraction, in [0, 1], of the drop channels'\n"
         "                         messages, each at random (default 0)\n"
         "  --drop-channels LIST   the channels dropped from (default STATE,COMMAND;\n"
         "                         forwarded ones)\n"
         "  --seed N               the drop decisions' seed (default 1): each channel's\n"
         "                         k-th message is dropped or not whatever the timing\n"
         "  --help                 this text\n"
         "It runs until SIGINT or SIGTERM, then prints per channel what it forwarded\n"
         "and dropped on stdout.\n"
         "Exit status: 0 stopped by SIGINT or SIGTERM, 1 an LCM URL that cannot be\n"
         "opened or a receive that failed, 2 bad usage.\n";
}

}  // namespace wbc::inject
