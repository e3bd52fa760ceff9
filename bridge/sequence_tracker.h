#pragma once
// The receiving side's view of a sender's 32-bit sequence numbers (the
// protocol's header seq, +1 per packet): which packets are newer than the
// last one taken, how many were skipped, and the count extended to 64 bits
// across the 2^32 wrap. Both ends of the link use it: the udp driver on the
// robot's sensors, wbc-robot-emulator on the bridge's targets.

#include <cstdint>

namespace wbc::bridge {

class SequenceTracker {
 public:
  // Takes `seq` if it is newer than the last one taken (or is the first):
  // returns how many numbers it skipped (0 for the next one), or -1 for a
  // packet that is not newer (a duplicate or one that arrived out of order;
  // it is not taken). Newer means within 2^31 ahead, modulo 2^32.
  int64_t Take(uint32_t seq) noexcept {
    if (!started_) {
      started_ = true;
      last_ = seq;
      return 0;
    }
    const int32_t ahead = static_cast<int32_t>(seq - static_cast<uint32_t>(last_));
    if (ahead <= 0) return -1;
    last_ += ahead;
    return ahead - 1;
  }

  bool started() const { return started_; }
  // The last seq taken, extended to 64 bits (the first one as it is).
  int64_t last() const { return last_; }

 private:
  bool started_ = false;
  int64_t last_ = 0;
};

}  // namespace wbc::bridge
