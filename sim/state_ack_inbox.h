#pragma once
// The receiving end of <prefix>STATE_ACK (wbc-sim --lockstep --lockstep-ack),
// without the network: decodes a raw LCM payload and tells whether the state
// the sim waits on has been acknowledged.

#include <cstdint>

#include "wbc/state_ack_t.hpp"

namespace wbc::sim {

class StateAckInbox {
 public:
  // acked() becomes true when an acknowledgement with state_seq arrives.
  void Expect(int64_t state_seq) {
    expected_state_seq_ = state_seq;
    acked_ = false;
  }
  bool acked() const { return acked_; }

  // Handles one payload of `size` bytes; false when it is not one
  // wbc.state_ack_t (nothing changes then). Allocates nothing.
  bool HandlePayload(const void* data, int size);

  int64_t received() const { return received_; }
  int64_t malformed() const { return malformed_; }

 private:
  wbc::state_ack_t ack_{};
  int64_t expected_state_seq_ = -1;
  bool acked_ = false;
  int64_t received_ = 0;
  int64_t malformed_ = 0;
};

}  // namespace wbc::sim
