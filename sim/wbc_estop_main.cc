// wbc-estop: sends a soft e-stop (or its reset) on <prefix>ESTOP.
//
//   wbc-estop [--reset] [--reason TEXT] [--lcm-url URL] [--channel-prefix P]
//
// The message is sent three times, 20 ms apart (UDP may drop one; a repeated
// STOP or RESET changes nothing), and the program exits 0. Exit 2: bad usage;
// 1: LCM could not be opened or a publish failed.

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "model/command_line.h"

namespace {

constexpr const char* kUsage =
    "usage: wbc-estop [--reset] [--reason TEXT] [--lcm-url URL] [--channel-prefix P]\n"
    "Sends a soft e-stop on <prefix>ESTOP (wbc.estop_t): wbc-sim damps every\n"
    "joint (kp = 0) and ignores commands until a reset. --reset releases it:\n"
    "the robot holds its measured position until the next command.\n"
    "  --reset                 send RESET instead of STOP\n"
    "  --reason TEXT           who and why, printed by the receiver (default: wbc-estop)\n"
    "  --lcm-url URL           (default udpm://239.255.76.67:7667?ttl=0)\n"
    "  --channel-prefix P      channel name prefix (default WBC_)\n"
    "  --help                  this text\n"
    "Exit status: 0 sent, 1 LCM could not be opened or a publish failed, 2 bad usage.\n";

int Usage(const std::string& why) {
  std::fprintf(stderr, "wbc-estop: %s\n%s", why.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  wbc::estop_t msg{};
  msg.action = wbc::estop_t::ACTION_STOP;
  msg.reason = "wbc-estop";
  std::string url = "udpm://239.255.76.67:7667?ttl=0";
  std::string prefix = "WBC_";
  for (int i = 1; i < argc; ++i) {
    // --option=value as well as --option value.
    const wbc::model::CommandLineArgument split = wbc::model::SplitArgument(argv[i]);
    std::string a = split.name;
    const std::string inline_value = split.value;
    const bool has_inline = split.has_value;
    auto value = [&](std::string* out) {
      if (has_inline) {
        *out = inline_value;
        return true;
      }
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    if (has_inline && (a == "--help" || a == "--reset")) return Usage(a + " takes no value");
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--reset") {
      msg.action = wbc::estop_t::ACTION_RESET;
    } else if (a == "--reason") {
      if (!value(&msg.reason)) return Usage("--reason expects a text");
    } else if (a == "--lcm-url") {
      if (!value(&url)) return Usage("--lcm-url expects a URL");
    } else if (a == "--channel-prefix") {
      if (!value(&prefix)) return Usage("--channel-prefix expects a prefix");
    } else {
      return Usage("unknown option '" + a + "'");
    }
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "wbc-estop: cannot open LCM at '%s'\n", url.c_str());
    return 1;
  }
  msg.utime = std::chrono::duration_cast<std::chrono::microseconds>(
                  std::chrono::system_clock::now().time_since_epoch())
                  .count();
  const std::string channel = prefix + "ESTOP";
  for (int k = 0; k < 3; ++k) {
    if (k > 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (lcm.publish(channel, &msg) != 0) {
      std::fprintf(stderr, "wbc-estop: publishing on %s failed\n", channel.c_str());
      return 1;
    }
  }
  std::printf("wbc-estop: %s sent on %s\n",
              msg.action == wbc::estop_t::ACTION_STOP ? "STOP" : "RESET", channel.c_str());
  return 0;
}
