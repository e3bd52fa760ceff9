#pragma once
// The fuzzer without the network: the wbc channels and their types, what
// was heard on them, and the choice of the next message to send (which
// kind, which channel, its payload). wbc_busfuzz_main.cc pumps LCM around
// it. The same seed, kinds, log and messages heard give the same messages.
//
// Each message: a kind drawn among the enabled ones, then, for random and
// garbage, a channel among all; for mutate and spoof, among those a real
// message was heard on (none yet: nothing is sent this time); for replay,
// the log's next event decides, its payload re-sent on this prefix's
// channel of the same suffix.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "inject/channel_fuzzer.h"
#include "inject/echo_filter.h"
#include "inject/fuzz_random.h"
#include "inject/fuzz_summary.h"
#include "inject/log_replay_source.h"
#include "inject/wire_names.h"

namespace wbc::inject {

// The suffixes of the wbc channels, each with its one type:
// STATE robot_state_t, COMMAND joint_command_t, STATUS controller_status_t,
// REFERENCE task_reference_t, STATE_ACK state_ack_t, ESTOP estop_t,
// SUPERVISOR supervisor_status_t, BRIDGE bridge_status_t, PLAN plan_check_t.
std::vector<std::string> ChannelSuffixes();

// A fuzzer of each of those channels under `prefix`, in that order.
std::vector<std::unique_ptr<ChannelFuzzer>> MakeChannels(const std::string& prefix);

class BusFuzzer {
 public:
  // kinds: not empty; kReplay only with a replay source (else ignored).
  // replay may be nullptr; it must outlive the fuzzer.
  BusFuzzer(const std::string& prefix, uint64_t seed, std::vector<FuzzKind> kinds,
            LogReplaySource* replay);

  // A message heard on `channel`: counted and kept as that channel's latest
  // unless it is one this fuzzer sent, or not one valid message of the type.
  void Hear(const std::string& channel, const void* data, int size);

  // The next message: false when nothing can be sent this time (mutate or
  // spoof drawn before anything was heard).
  bool Next(std::string* channel, std::vector<uint8_t>* payload);

  const std::vector<std::unique_ptr<ChannelFuzzer>>& channels() const { return channels_; }
  const FuzzSummary& summary() const { return summary_; }

 private:
  int ChannelIndex(const std::string& channel) const;
  // For kind (not kReplay): a channel index, -1 if none fits.
  int PickChannel(FuzzKind kind);
  bool Make(FuzzKind kind, int channel, std::vector<uint8_t>* payload);

  std::vector<std::unique_ptr<ChannelFuzzer>> channels_;
  FuzzRandom random_;
  std::vector<FuzzKind> kinds_;
  LogReplaySource* replay_;
  WireNames names_;
  EchoFilter echoes_;
  FuzzSummary summary_;
  std::vector<uint8_t> valid_, other_, negative_;  // Garbage's inputs, reused
};

}  // namespace wbc::inject
