#pragma once
// wbc-busfuzz's command line (model/command_line.h's rules) and usage.

#include <cstdint>
#include <string>
#include <vector>

#include "inject/fuzz_summary.h"

namespace wbc::inject {

struct BusfuzzOptions {
  bool help = false;
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string prefix = "WBC_";
  uint64_t seed = 1;
  double rate_hz = 200.0;
  double duration_s = 10.0;  // wall clock; 0: until SIGINT or SIGTERM
  // --mode: random (kRandom and kGarbage), mutate, spoof, replay; all.
  std::vector<FuzzKind> kinds;
  std::string log;  // --log: the replay's recording
};

// Throws model::UsageError: an unknown option, a bad value, a mode that is
// none, replay asked for without --log.
BusfuzzOptions ParseBusfuzzOptions(const std::vector<std::string>& args);

std::string BusfuzzUsage();

}  // namespace wbc::inject
