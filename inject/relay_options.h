#pragma once
// Command-line options of wbc-relay, parsed and validated in one place.
//
// The relay sits between two LCM buses: the robot side's (wbc-sim or
// wbc-hwbridge, URL A) and the controller side's (wbcd, URL B). Each
// direction has its own list of channels, and the two lists never share a
// name: a channel the relay publishes on one bus is one it does not listen
// to there, so nothing it forwards comes back to it.

#include <cstdint>
#include <string>
#include <vector>

#include "model/command_line.h"

namespace wbc::inject {

using model::UsageError;

struct RelayOptions {
  std::string robot_url;       // A: the robot side's bus (required)
  std::string controller_url;  // B: the controller side's bus (required)
  std::string channel_prefix = "WBC_";
  // Channel suffixes (the prefix goes in front) forwarded A -> B and B -> A.
  // REFERENCE goes A -> B: the client (wbc-scenario, wbc-ctl) is on the
  // robot's side; put it in the other list when the client is on wbcd's.
  std::vector<std::string> to_controller{"STATE", "REFERENCE"};
  std::vector<std::string> to_robot{"COMMAND", "STATUS", "PLAN"};
  double drop = 0.0;  // fraction of the drop channels' messages dropped, [0, 1]
  std::vector<std::string> drop_channels{"STATE", "COMMAND"};  // suffixes, forwarded ones
  std::uint64_t seed = 1;  // of the drop decisions
  bool help = false;
};

// Parses argv[1..] (args excludes the program name). Throws UsageError for
// an unknown option, a missing or malformed value, --robot-url or
// --controller-url missing or naming the same bus (address and port; the
// options after '?' do not make another bus), a drop fraction outside
// [0, 1], an empty or repeated channel, a channel in both directions, or a
// drop channel that is not forwarded.
RelayOptions ParseRelayOptions(const std::vector<std::string>& args);

// "STATE,COMMAND" -> {"STATE", "COMMAND"}; throws UsageError (naming
// `option`) for an empty item or a repeated one.
std::vector<std::string> ParseChannelList(const std::string& option, const std::string& text);

// The --help text.
std::string RelayUsage();

}  // namespace wbc::inject
