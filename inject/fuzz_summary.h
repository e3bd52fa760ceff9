#pragma once
// What the fuzzer sent, per channel and kind, and heard, for the summary it
// prints at the end: one line of totals ("wbc-busfuzz: sent=N random=N
// ... peak_rss_kb=N", fields as tests/support/program_run.h's SummaryField
// reads them), then a line per channel.

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace wbc::inject {

// The kinds of message sent (busfuzz_options.h's modes: random is kRandom
// and kGarbage).
enum class FuzzKind { kRandom, kGarbage, kMutate, kSpoof, kReplay };
inline constexpr int kNumFuzzKinds = 5;
const char* FuzzKindName(FuzzKind kind);

class FuzzSummary {
 public:
  // The channels, in the order of the index the counts take.
  explicit FuzzSummary(std::vector<std::string> channels);

  void Sent(int channel, FuzzKind kind) { ++sent_[Index(channel, kind)]; }
  void Heard(int channel) { ++heard_[static_cast<std::size_t>(channel)]; }
  // A message heard that was one the fuzzer had sent.
  void Echo() { ++echoes_; }

  int64_t sent(int channel, FuzzKind kind) const { return sent_[Index(channel, kind)]; }
  int64_t sent(FuzzKind kind) const;
  int64_t sent() const;
  int64_t heard(int channel) const { return heard_[static_cast<std::size_t>(channel)]; }

  // peak_rss_kb: the process's VmHWM (PeakRssKb), printed as it is.
  void Print(std::ostream& out, long peak_rss_kb) const;

 private:
  std::size_t Index(int channel, FuzzKind kind) const {
    return static_cast<std::size_t>(channel) * kNumFuzzKinds + static_cast<std::size_t>(kind);
  }
  std::vector<std::string> channels_;
  std::vector<int64_t> sent_, heard_;
  int64_t echoes_ = 0;
};

// This process's peak resident set (VmHWM of /proc/self/status), kB; -1
// when it cannot be read.
long PeakRssKb();

}  // namespace wbc::inject
