#include "inject/echo_filter.h"

namespace wbc::inject {

uint64_t EchoFilter::Hash(const std::string& channel, const void* data, int size) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  const auto mix = [&h](uint8_t byte) { h = (h ^ byte) * 1099511628211ull; };
  for (char c : channel) mix(static_cast<uint8_t>(c));
  mix(0);
  const auto* bytes = static_cast<const uint8_t*>(data);
  for (int i = 0; i < size; ++i) mix(bytes[i]);
  return h;
}

void EchoFilter::Sent(const std::string& channel, const void* data, int size) {
  hashes_[static_cast<std::size_t>(next_)] = Hash(channel, data, size);
  next_ = (next_ + 1) % kSize;
  if (count_ < kSize) ++count_;
}

bool EchoFilter::IsEcho(const std::string& channel, const void* data, int size) const {
  const uint64_t h = Hash(channel, data, size);
  for (int i = 0; i < count_; ++i)
    if (hashes_[static_cast<std::size_t>(i)] == h) return true;
  return false;
}

}  // namespace wbc::inject
