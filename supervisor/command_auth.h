#pragma once
// Authentication of joint commands with the shared key (CommandKey):
// libsodium's crypto_auth (HMAC-SHA512-256, 32-byte tags) over the
// command's LCM encoding with an empty tag; the wire format is
// lcmtypes/joint_command_t.lcm's auth_tag_size and auth_tag. wbcd signs
// every command it publishes, the robot side's CommandInbox verifies.

#include <cstdint>
#include <vector>

#include "supervisor/command_key.h"
#include "wbc/joint_command_t.hpp"

namespace wbc::supervisor {

class CommandAuthenticator {
 public:
  static constexpr int kTagSize = 32;  // libsodium's crypto_auth_BYTES

  // Keeps a copy of the key. Initialises libsodium (once per process);
  // throws std::runtime_error if it cannot be.
  explicit CommandAuthenticator(const CommandKey& key);

  // Sets cmd->auth_tag_size = kTagSize and cmd->auth_tag to the tag of cmd
  // as it is otherwise. Returns false, with cmd's tag left empty
  // (auth_tag_size 0), when cmd's arrays do not match their counts
  // (lcmtypes::ArraySizeError). Allocates only while the scratch encoding
  // or the tag's vector grows (the first call).
  bool Sign(wbc::joint_command_t* cmd);

  // Whether `payload` (size bytes, the encoding cmd was decoded from:
  // lcmtypes::DecodeMessage said kOk) carries a tag of this key:
  // cmd.auth_tag_size == kTagSize and the tag verifies over the bytes as
  // received. Not over a re-encoding of cmd: the decoder accepts a few
  // non-canonical bytes (a string's terminator is not checked), which would
  // then go unauthenticated. Compares in constant time; no allocation.
  bool Verify(const wbc::joint_command_t& cmd, const void* payload, int size) const;

 private:
  CommandKey key_;
  std::vector<uint8_t> scratch_;  // Sign's encoding, kept to reuse its memory
};

}  // namespace wbc::supervisor
