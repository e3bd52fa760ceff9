#pragma once
// One wbc channel as the fuzzer sees it: its type, the latest real message
// heard on it (one, replaced by the next: bounded memory), and the
// payloads of each kind of fuzz for it. TypedChannel<Msg> implements it for
// a wbc type with the generators of message_fuzz.h, all of whose families
// are included here: the template finds their overloads by ordinary lookup
// (the messages' namespace, wbc, is not theirs), so they must be declared
// before it.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "inject/command_fuzz.h"
#include "inject/fuzz_random.h"
#include "inject/garbage_payloads.h"
#include "inject/message_fuzz.h"
#include "inject/reference_fuzz.h"
#include "inject/report_fuzz.h"
#include "inject/signal_fuzz.h"
#include "inject/state_fuzz.h"
#include "inject/status_fuzz.h"
#include "inject/wire_names.h"
#include "lcmtypes/lcm_codec.h"

namespace wbc::inject {

class ChannelFuzzer {
 public:
  ChannelFuzzer(std::string suffix, std::string channel)
      : suffix_(std::move(suffix)), channel_(std::move(channel)) {}
  virtual ~ChannelFuzzer() = default;

  const std::string& suffix() const { return suffix_; }    // "STATE"
  const std::string& channel() const { return channel_; }  // the prefix and the suffix
  virtual const char* type_name() const = 0;                // "robot_state_t"

  // A real message heard on the channel: kept as the latest when it is one
  // valid message of the type (its names learnt into *names); returns
  // whether it was.
  virtual bool Hear(const void* data, int size, WireNames* names) = 0;
  bool heard() const { return heard_; }

  // Each writes one payload into *out. Random: a well-typed random message.
  // Mutated, spoofed: from the latest real message; false before one was
  // heard. NegativeCount: false for a type without counts. Replayed: from
  // a logged payload of this channel, altered; false when it is not one
  // valid message of the type.
  virtual void EncodeRandom(FuzzRandom& r, const WireNames& names, std::vector<uint8_t>* out) = 0;
  virtual bool EncodeMutated(FuzzRandom& r, std::vector<uint8_t>* out) = 0;
  virtual bool EncodeSpoofed(FuzzRandom& r, std::vector<uint8_t>* out) = 0;
  virtual bool EncodeNegativeCount(FuzzRandom& r, std::vector<uint8_t>* out) = 0;
  virtual bool EncodeReplayed(const void* data, int size, FuzzRandom& r,
                              std::vector<uint8_t>* out) = 0;

 protected:
  bool heard_ = false;

 private:
  std::string suffix_, channel_;
};

// Learning names from a message: only states and statuses carry any.
template <class Msg>
void LearnNames(const Msg&, WireNames*) {}
// Making a message safe to send: only the e-stop needs it (signal_fuzz.h).
template <class Msg>
void Disarm(FuzzRandom&, Msg*) {}

template <class Msg>
class TypedChannel final : public ChannelFuzzer {
 public:
  TypedChannel(std::string suffix, std::string channel, const char* type_name)
      : ChannelFuzzer(std::move(suffix), std::move(channel)), type_name_(type_name) {}

  const char* type_name() const override { return type_name_; }

  bool Hear(const void* data, int size, WireNames* names) override {
    if (lcmtypes::DecodeMessage(data, size, &scratch_) != lcmtypes::DecodeStatus::kOk) return false;
    std::swap(latest_, scratch_);
    heard_ = true;
    LearnNames(latest_, names);
    return true;
  }

  void EncodeRandom(FuzzRandom& r, const WireNames& names, std::vector<uint8_t>* out) override {
    Randomize(r, names, &scratch_);
    Send(r, out);
  }
  bool EncodeMutated(FuzzRandom& r, std::vector<uint8_t>* out) override {
    if (!heard_) return false;
    scratch_ = latest_;
    Mutate(r, &scratch_);
    Send(r, out);
    return true;
  }
  bool EncodeSpoofed(FuzzRandom& r, std::vector<uint8_t>* out) override {
    if (!heard_) return false;
    scratch_ = latest_;
    Retime(r, latest_, &scratch_);
    Nudge(r, &scratch_);
    Send(r, out);
    return true;
  }
  bool EncodeNegativeCount(FuzzRandom& r, std::vector<uint8_t>* out) override {
    Randomize(r, WireNames{}, &scratch_);
    const int offset = NegateCount(r, &scratch_);
    if (offset < 0) return false;
    Send(r, out);
    WriteCount(offset, static_cast<int32_t>(-r.Int(1, 1000)), out);
    return true;
  }
  // As message_fuzz.h says: retimed to the live stream and nudged (when a
  // live message was heard), mutated and nudged (a mutation may find
  // nothing to change: no wrenches to scale), or nudged with the recorded
  // identity, seq and utime.
  bool EncodeReplayed(const void* data, int size, FuzzRandom& r,
                      std::vector<uint8_t>* out) override {
    if (lcmtypes::DecodeMessage(data, size, &scratch_) != lcmtypes::DecodeStatus::kOk) return false;
    const double draw = r.Uniform(0.0, 1.0);
    if (draw < 0.5 && heard_) {
      Retime(r, latest_, &scratch_);
      Nudge(r, &scratch_);
    } else if (draw < 0.75) {
      Mutate(r, &scratch_);
      Nudge(r, &scratch_);
    } else {
      Nudge(r, &scratch_);
    }
    Send(r, out);
    return true;
  }

 private:
  // Every generator keeps the arrays as long as their counts, so the
  // encoding cannot fail.
  void Send(FuzzRandom& r, std::vector<uint8_t>* out) {
    Disarm(r, &scratch_);
    lcmtypes::EncodeMessage(scratch_, out);
  }

  const char* type_name_;
  Msg latest_{}, scratch_{};
};

}  // namespace wbc::inject
