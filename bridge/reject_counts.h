#pragma once
// Datagrams refused by the codec, counted per DecodeResult: a fixed array,
// so whatever arrives the memory stays bounded. Both ends of the link use
// it for their counts, their once-per-reason messages and their summaries.

#include <array>
#include <cstdint>
#include <string>

#include "bridge/udp_protocol.h"

namespace wbc::bridge {

class RejectCounts {
 public:
  // Counts one datagram refused for `result` (not kOk). Returns true the
  // first time this reason is counted (the caller reports it once).
  bool Add(DecodeResult result) noexcept {
    return counts_[static_cast<int>(result)]++ == 0;
  }
  int64_t count(DecodeResult result) const { return counts_[static_cast<int>(result)]; }
  int64_t total() const {
    int64_t sum = 0;
    for (const int64_t c : counts_) sum += c;
    return sum;
  }
  // The nonzero counts as "bad_crc=2 bad_layout=1", "" for none (for a
  // summary line; allocates).
  std::string Text() const {
    std::string text;
    for (int r = 0; r < kNumDecodeResults; ++r) {
      if (counts_[r] == 0) continue;
      if (!text.empty()) text += ' ';
      text += std::string(DecodeResultText(static_cast<DecodeResult>(r))) + '=' +
              std::to_string(counts_[r]);
    }
    return text;
  }

 private:
  std::array<int64_t, kNumDecodeResults> counts_{};
};

}  // namespace wbc::bridge
