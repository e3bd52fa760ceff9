#pragma once
// The fuzzer hears its own messages (LCM delivers a publisher's messages to
// its own subscriptions too); they must not become the "latest real
// message" it mutates and spoofs. It remembers a hash of each payload it
// sent, the last kSize of them in a ring (bounded memory), and tells a
// heard payload that is one of them.

#include <array>
#include <cstdint>
#include <string>

namespace wbc::inject {

class EchoFilter {
 public:
  static constexpr int kSize = 1024;

  void Sent(const std::string& channel, const void* data, int size);
  // Whether (channel, payload) is one of the last kSize sent.
  bool IsEcho(const std::string& channel, const void* data, int size) const;

 private:
  static uint64_t Hash(const std::string& channel, const void* data, int size);
  std::array<uint64_t, kSize> hashes_{};
  int next_ = 0, count_ = 0;
};

}  // namespace wbc::inject
