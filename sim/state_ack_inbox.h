#pragma once
// The receiving end of <prefix>STATE_ACK (wbc-sim --lockstep --lockstep-ack),
// without the network: decodes a raw LCM payload and tells whether the state
// the sim waits on has been acknowledged. An acknowledgement names the state
// by its seq and its utime (the runner copies both from the state it
// handled): one with the right seq but another utime acknowledges another
// state (a forgery taken in the real one's place, or a guess) and does not
// count. With a key (wbc-sim --key) only signed acknowledgements count (the
// runner signs them with the same key); without one, one forged from the
// state heard on the bus is not told apart.

#include <cstdint>

#include "supervisor/message_auth.h"
#include "wbc/state_ack_t.hpp"

namespace wbc::sim {

class StateAckInbox {
 public:
  // authenticator: the key's (outlives the inbox), or nullptr: tags ignored.
  explicit StateAckInbox(const supervisor::MessageAuthenticator* authenticator = nullptr)
      : authenticator_(authenticator) {}

  // acked() becomes true when an acknowledgement with state_seq and utime
  // arrives.
  void Expect(int64_t state_seq, int64_t utime) {
    expected_state_seq_ = state_seq;
    expected_utime_ = utime;
    acked_ = false;
  }
  bool acked() const { return acked_; }

  // Handles one payload of `size` bytes; false when it is not one
  // wbc.state_ack_t (nothing changes then). Allocates nothing.
  bool HandlePayload(const void* data, int size);

  int64_t received() const { return received_; }
  int64_t malformed() const { return malformed_; }
  // Decodable acknowledgements of the expected seq with another utime.
  int64_t mismatched() const { return mismatched_; }
  // With a key: acknowledgements without a valid tag (they count for nothing).
  int64_t unauthenticated() const { return unauthenticated_; }

 private:
  const supervisor::MessageAuthenticator* authenticator_;
  wbc::state_ack_t ack_{};
  int64_t expected_state_seq_ = -1;
  int64_t expected_utime_ = 0;
  bool acked_ = false;
  int64_t received_ = 0;
  int64_t malformed_ = 0;
  int64_t mismatched_ = 0;
  int64_t unauthenticated_ = 0;
};

}  // namespace wbc::sim
