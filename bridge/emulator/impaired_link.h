#pragma once
// One direction of the emulated link between the robot and the bridge:
// each datagram is lost with probability `loss`, or held for a latency
// with a Gaussian jitter before it leaves. A datagram never overtakes the
// one before it (jitter delays, it does not reorder: one cable, one switch).
// The datagrams wait in a fixed ring of slots, so the memory is bounded
// whatever is sent; a datagram that finds the ring full is dropped too.
// Network-free: the caller sends what Pop releases.

#include <climits>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bridge/emulator/noise_source.h"

namespace wbc::bridge::emulator {

struct LinkImpairment {
  double latency_ms = 0.5;  // mean one-way delay, >= 0
  double jitter_ms = 0.2;   // its standard deviation, >= 0 (the delay is kept >= 0)
  double loss = 0.0;        // fraction of datagrams lost, in [0, 1]
};

class ImpairedLink {
 public:
  // Room for `capacity` datagrams of at most max_bytes each (a longer one is
  // dropped). Allocates here only.
  ImpairedLink(const LinkImpairment& impairment, uint64_t seed, std::size_t capacity,
               std::size_t max_bytes);

  // A datagram sent at now_us: lost (false), or queued to leave after its
  // delay (true). No allocation.
  bool Push(int64_t now_us, const uint8_t* data, std::size_t size) noexcept;
  // The oldest queued datagram if its time has come by now_us: its bytes
  // (valid until the next Push) and size; nullptr when none is due.
  const uint8_t* Pop(int64_t now_us, std::size_t* size) noexcept;
  // When the oldest queued datagram is due; LLONG_MAX when none is queued.
  int64_t next_release_us() const noexcept;

  int64_t lost() const { return lost_; }          // by the loss fraction
  int64_t overflowed() const { return overflowed_; }  // ring full or too long
  std::size_t queued() const { return count_; }

 private:
  struct Slot {
    int64_t release_us = 0;
    std::size_t size = 0;
  };
  LinkImpairment impairment_;
  NoiseSource noise_;
  std::size_t max_bytes_;
  std::vector<Slot> slots_;
  std::vector<uint8_t> bytes_;  // slots_.size() x max_bytes_
  std::size_t head_ = 0, count_ = 0;
  int64_t last_release_us_ = LLONG_MIN;
  int64_t lost_ = 0, overflowed_ = 0;
};

}  // namespace wbc::bridge::emulator
