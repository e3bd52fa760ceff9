#include "bridge/emulator/impaired_link.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace wbc::bridge::emulator {

ImpairedLink::ImpairedLink(const LinkImpairment& impairment, uint64_t seed, std::size_t capacity,
                           std::size_t max_bytes)
    : impairment_(impairment),
      noise_(seed),
      max_bytes_(max_bytes),
      slots_(capacity),
      bytes_(capacity * max_bytes) {}

bool ImpairedLink::Push(int64_t now_us, const uint8_t* data, std::size_t size) noexcept {
  if (noise_.Chance(impairment_.loss)) {
    ++lost_;
    return false;
  }
  if (count_ == slots_.size() || size > max_bytes_) {
    ++overflowed_;
    return false;
  }
  const double delay_ms =
      std::max(0.0, impairment_.latency_ms + impairment_.jitter_ms * noise_.Normal());
  const int64_t release_us =
      std::max<int64_t>(last_release_us_, now_us + std::llround(delay_ms * 1000.0));
  last_release_us_ = release_us;
  const std::size_t at = (head_ + count_) % slots_.size();
  slots_[at] = {release_us, size};
  std::memcpy(bytes_.data() + at * max_bytes_, data, size);
  ++count_;
  return true;
}

const uint8_t* ImpairedLink::Pop(int64_t now_us, std::size_t* size) noexcept {
  if (count_ == 0 || slots_[head_].release_us > now_us) return nullptr;
  const std::size_t at = head_;
  head_ = (head_ + 1) % slots_.size();
  --count_;
  *size = slots_[at].size;
  return bytes_.data() + at * max_bytes_;
}

int64_t ImpairedLink::next_release_us() const noexcept {
  return count_ == 0 ? LLONG_MAX : slots_[head_].release_us;
}

}  // namespace wbc::bridge::emulator
