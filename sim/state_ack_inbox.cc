#include "sim/state_ack_inbox.h"

#include "lcmtypes/lcm_codec.h"

namespace wbc::sim {

bool StateAckInbox::HandlePayload(const void* data, int size) {
  ++received_;
  if (wbc::lcmtypes::DecodeMessage(data, size, &ack_) != wbc::lcmtypes::DecodeStatus::kOk) {
    ++malformed_;
    return false;
  }
  if (authenticator_ != nullptr && !authenticator_->Verify(ack_, data, size)) {
    ++unauthenticated_;
    return true;
  }
  if (ack_.state_seq != expected_state_seq_) return true;
  if (ack_.utime == expected_utime_) acked_ = true;
  else ++mismatched_;
  return true;
}

}  // namespace wbc::sim
