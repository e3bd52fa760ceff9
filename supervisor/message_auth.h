#pragma once
// Authentication of the wbc messages with the shared key (CommandKey):
// libsodium's crypto_auth (HMAC-SHA512-256, 32-byte tags) over a message's
// LCM encoding with an empty tag. Every message type that carries
// `int32_t auth_tag_size; byte auth_tag[auth_tag_size];` as its last two
// fields (joint_command_t, robot_state_t, task_reference_t,
// controller_status_t, state_ack_t) is signed and verified the same way:
// the signed bytes are the encoding up to auth_tag_size, then four zero
// bytes (auth_tag_size = 0), a prefix of the bytes sent. With --key, wbcd
// signs its commands and statuses and verifies states and references; the
// robot side (RobotBus) signs its states and verifies commands; the
// scenario runner and wbc-ctl sign their references and acknowledgements.

#include <cstdint>
#include <vector>

#include "lcmtypes/lcm_codec.h"
#include "supervisor/command_key.h"

namespace wbc::supervisor {

class MessageAuthenticator {
 public:
  static constexpr int kTagSize = 32;  // libsodium's crypto_auth_BYTES

  // Keeps a copy of the key. Initialises libsodium (once per process);
  // throws std::runtime_error if it cannot be.
  explicit MessageAuthenticator(const CommandKey& key);

  // Sets msg->auth_tag_size = kTagSize and msg->auth_tag to the tag of msg
  // as it is otherwise. Returns false, with msg's tag left empty
  // (auth_tag_size 0), when msg's arrays do not match their counts
  // (lcmtypes::ArraySizeError). Allocates only while the scratch encoding
  // or the tag's vector grows (the first call).
  template <class Msg>
  bool Sign(Msg* msg) {
    msg->auth_tag_size = 0;
    msg->auth_tag.clear();
    const int size = wbc::lcmtypes::EncodeMessage(*msg, &scratch_);
    if (size < 0) return false;
    msg->auth_tag.resize(kTagSize);
    TagOfEncoding(scratch_.data(), size, msg->auth_tag.data());
    msg->auth_tag_size = kTagSize;
    return true;
  }

  // msg's encoding as Sign(&copy) then EncodeMessage(copy) would give it,
  // without the second encoding: encodes msg (whose tag must be empty:
  // auth_tag_size 0) once into *buffer, then writes the tag's count and
  // appends the tag. For the messages sent every tick. Returns the size, or
  // -1 (msg already tagged, or its arrays do not match their counts).
  // Allocates only while *buffer grows.
  template <class Msg>
  int EncodeSigned(const Msg& msg, std::vector<uint8_t>* buffer) const {
    if (msg.auth_tag_size != 0 || !msg.auth_tag.empty()) return -1;
    const int size = wbc::lcmtypes::EncodeMessage(msg, buffer);
    if (size < 0) return -1;
    AppendTag(buffer);
    return size + kTagSize;
  }

  // Whether `payload` (size bytes, the encoding msg was decoded from:
  // lcmtypes::DecodeMessage said kOk) carries a tag of this key:
  // msg.auth_tag_size == kTagSize and the tag verifies over the bytes as
  // received. Not over a re-encoding of msg: the decoder accepts a few
  // non-canonical bytes (a string's terminator is not checked), which would
  // then go unauthenticated. Compares in constant time; no allocation.
  template <class Msg>
  bool Verify(const Msg& msg, const void* payload, int size) const {
    return VerifyTag(msg.auth_tag_size, msg.auth_tag, payload, size);
  }

 private:
  // The tag of a message whose encoding with an empty tag is
  // encoding[0, size) (it ends with auth_tag_size = 0).
  void TagOfEncoding(const uint8_t* encoding, int size, uint8_t* tag) const;
  // *encoding ends with auth_tag_size = 0: sets it to kTagSize and appends
  // the tag of the bytes before.
  void AppendTag(std::vector<uint8_t>* encoding) const;
  bool VerifyTag(int32_t tag_size, const std::vector<uint8_t>& tag, const void* payload, int size) const;

  CommandKey key_;
  std::vector<uint8_t> scratch_;  // Sign's encoding, kept to reuse its memory
};

}  // namespace wbc::supervisor
