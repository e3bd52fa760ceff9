#include "inject/bus_fuzzer.h"

#include <utility>

namespace wbc::inject {
namespace {

std::vector<std::string> ChannelNames(const std::vector<std::unique_ptr<ChannelFuzzer>>& channels) {
  std::vector<std::string> names;
  for (const auto& c : channels) names.push_back(c->channel() + " (" + c->type_name() + ")");
  return names;
}

}  // namespace

std::vector<std::string> ChannelSuffixes() {
  std::vector<std::string> suffixes;
  for (const auto& c : MakeChannels("")) suffixes.push_back(c->suffix());
  return suffixes;
}

std::vector<std::unique_ptr<ChannelFuzzer>> MakeChannels(const std::string& prefix) {
  std::vector<std::unique_ptr<ChannelFuzzer>> c;
  const auto add = [&](auto typed) { c.push_back(std::move(typed)); };
  add(std::make_unique<TypedChannel<wbc::robot_state_t>>("STATE", prefix + "STATE", "robot_state_t"));
  add(std::make_unique<TypedChannel<wbc::joint_command_t>>("COMMAND", prefix + "COMMAND",
                                                           "joint_command_t"));
  add(std::make_unique<TypedChannel<wbc::controller_status_t>>("STATUS", prefix + "STATUS",
                                                               "controller_status_t"));
  add(std::make_unique<TypedChannel<wbc::task_reference_t>>("REFERENCE", prefix + "REFERENCE",
                                                            "task_reference_t"));
  add(std::make_unique<TypedChannel<wbc::state_ack_t>>("STATE_ACK", prefix + "STATE_ACK",
                                                       "state_ack_t"));
  add(std::make_unique<TypedChannel<wbc::estop_t>>("ESTOP", prefix + "ESTOP", "estop_t"));
  add(std::make_unique<TypedChannel<wbc::supervisor_status_t>>("SUPERVISOR", prefix + "SUPERVISOR",
                                                               "supervisor_status_t"));
  add(std::make_unique<TypedChannel<wbc::bridge_status_t>>("BRIDGE", prefix + "BRIDGE",
                                                           "bridge_status_t"));
  add(std::make_unique<TypedChannel<wbc::plan_check_t>>("PLAN", prefix + "PLAN", "plan_check_t"));
  return c;
}

BusFuzzer::BusFuzzer(const std::string& prefix, uint64_t seed, std::vector<FuzzKind> kinds,
                     LogReplaySource* replay)
    : channels_(MakeChannels(prefix)),
      random_(seed),
      replay_(replay),
      names_(DefaultWireNames()),
      summary_(ChannelNames(channels_)) {
  for (FuzzKind k : kinds)
    if (k != FuzzKind::kReplay || replay_ != nullptr) kinds_.push_back(k);
}

int BusFuzzer::ChannelIndex(const std::string& channel) const {
  for (std::size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i]->channel() == channel) return static_cast<int>(i);
  return -1;
}

void BusFuzzer::Hear(const std::string& channel, const void* data, int size) {
  const int c = ChannelIndex(channel);
  if (c < 0) return;
  if (echoes_.IsEcho(channel, data, size)) {
    summary_.Echo();
    return;
  }
  summary_.Heard(c);
  channels_[static_cast<std::size_t>(c)]->Hear(data, size, &names_);
}

int BusFuzzer::PickChannel(FuzzKind kind) {
  const bool needs_heard = kind == FuzzKind::kMutate || kind == FuzzKind::kSpoof;
  std::vector<int> fit;
  for (std::size_t i = 0; i < channels_.size(); ++i)
    if (!needs_heard || channels_[i]->heard()) fit.push_back(static_cast<int>(i));
  return fit.empty() ? -1 : random_.Pick(fit);
}

bool BusFuzzer::Make(FuzzKind kind, int channel, std::vector<uint8_t>* payload) {
  ChannelFuzzer& c = *channels_[static_cast<std::size_t>(channel)];
  switch (kind) {
    case FuzzKind::kRandom: c.EncodeRandom(random_, names_, payload); return true;
    case FuzzKind::kGarbage: {
      c.EncodeRandom(random_, names_, &valid_);
      ChannelFuzzer& other = *channels_[static_cast<std::size_t>(
          (channel + random_.Int(1, static_cast<int64_t>(channels_.size()) - 1)) %
          static_cast<int64_t>(channels_.size()))];
      other.EncodeRandom(random_, names_, &other_);
      if (!c.EncodeNegativeCount(random_, &negative_)) negative_.clear();
      Garbage(random_, valid_, other_, negative_, payload);
      return true;
    }
    case FuzzKind::kMutate: return c.EncodeMutated(random_, payload);
    case FuzzKind::kSpoof: return c.EncodeSpoofed(random_, payload);
    case FuzzKind::kReplay: break;
  }
  return false;
}

bool BusFuzzer::Next(std::string* channel, std::vector<uint8_t>* payload) {
  if (kinds_.empty()) return false;
  const FuzzKind kind = random_.Pick(kinds_);
  int c = -1;
  if (kind == FuzzKind::kReplay) {
    int suffix = -1;
    const lcm::LogEvent& event = replay_->Next(&suffix);
    c = suffix;  // the source's suffixes are ChannelSuffixes(), in the channels' order
    if (!channels_[static_cast<std::size_t>(c)]->EncodeReplayed(event.data, event.datalen,
                                                                random_, payload))
      payload->assign(static_cast<const uint8_t*>(event.data),
                      static_cast<const uint8_t*>(event.data) + event.datalen);  // as recorded
  } else {
    c = PickChannel(kind);
    if (c < 0 || !Make(kind, c, payload)) return false;
  }
  *channel = channels_[static_cast<std::size_t>(c)]->channel();
  echoes_.Sent(*channel, payload->data(), static_cast<int>(payload->size()));
  summary_.Sent(c, kind);
  return true;
}

}  // namespace wbc::inject
