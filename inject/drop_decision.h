#pragma once
// Whether a relayed message is dropped: each message independently with a
// given probability, from a generator of its own per channel, so that which
// of a channel's messages are dropped depends on the seed and on the
// message's place in that channel alone, not on how the channels' messages
// interleave (a rerun with the same seed drops the same seqs).

#include <cstdint>
#include <random>

namespace wbc::inject {

class DropDecision {
 public:
  // fraction in [0, 1]: 0 never drops, 1 always. `stream` tells channels
  // apart under one seed.
  DropDecision(double fraction, std::uint64_t seed, std::uint64_t stream);

  // The next message's fate: true to drop it.
  bool Drop();

 private:
  double fraction_;
  std::mt19937_64 generator_;  // specified by the standard: the same draws everywhere
};

}  // namespace wbc::inject
