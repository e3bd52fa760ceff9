// wbc-busfuzz: hostile messages on every wbc channel while the real
// processes run (busfuzz_options.h for the command line). LCM is pumped
// here and nowhere else; what to send is bus_fuzzer.h's choice.

#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "inject/bus_fuzzer.h"
#include "inject/busfuzz_options.h"
#include "inject/log_replay_source.h"
#include "lcmtypes/lcm_url.h"
#include "model/program_main.h"

namespace {

using namespace wbc::inject;
using Clock = std::chrono::steady_clock;

// What main loads before the bus opens: the replay's log, if any.
struct Loaded {
  std::unique_ptr<LogReplaySource> replay;
};

// Every wbc channel's messages, to the fuzzer.
struct Listener {
  BusFuzzer* fuzzer;
  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    fuzzer->Hear(channel, rbuf->data, static_cast<int>(rbuf->data_size));
  }
};

int Run(const BusfuzzOptions& options, Loaded& loaded) {
  lcm::LCM lcm(wbc::lcmtypes::WithReceiveBuffer(options.lcm_url));
  if (!lcm.good()) {
    std::cerr << "wbc-busfuzz: cannot open LCM at '" << options.lcm_url << "'\n";
    return 1;
  }
  BusFuzzer fuzzer(options.prefix, options.seed, options.kinds, loaded.replay.get());
  Listener listener{&fuzzer};
  for (const auto& c : fuzzer.channels()) lcm.subscribe(c->channel(), &Listener::OnMessage, &listener);

  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options.rate_hz));
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(options.duration_s));
  auto next = start;
  std::string channel;
  std::vector<uint8_t> payload;
  while (!wbc::model::StopRequested() && (options.duration_s == 0.0 || Clock::now() < end)) {
    const auto now = Clock::now();
    if (now >= next) {
      if (fuzzer.Next(&channel, &payload))
        lcm.publish(channel, payload.data(), static_cast<unsigned>(payload.size()));
      next += period;
      if (now - next > std::chrono::seconds(1)) next = now;  // behind: no burst to catch up
      continue;
    }
    const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(next - now).count();
    // A signal interrupts the wait (EINTR): the loop ends, not an error.
    if (lcm.handleTimeout(static_cast<int>(wait_ms) + 1) < 0 && !wbc::model::StopRequested()) {
      std::cerr << "wbc-busfuzz: LCM receive failed\n";
      return 1;
    }
  }
  fuzzer.summary().Print(std::cout, PeakRssKb());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return wbc::model::ProgramMain<BusfuzzOptions, Loaded>(
      "wbc-busfuzz", argc, argv, ParseBusfuzzOptions, BusfuzzUsage,
      [](const BusfuzzOptions& o) {
        Loaded loaded;
        if (!o.log.empty())
          loaded.replay = std::make_unique<LogReplaySource>(o.log, ChannelSuffixes());
        return loaded;
      },
      Run);
}
