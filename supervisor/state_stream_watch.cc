#include "supervisor/state_stream_watch.h"

#include <cstring>

#include "lcmtypes/lcm_codec.h"

namespace wbc::supervisor {

void StateStreamWatch::Published(int64_t seq, const std::vector<uint8_t>& payload) {
  published_payload_.assign(payload.begin(), payload.end());
  published_seq_ = seq;
  has_published_ = true;
  echo_seen_ = false;
  displaced_ = false;
  if (has_ahead_ && ahead_seq_ >= seq) Displace();
}

void StateStreamWatch::Displace() {
  if (!displaced_) ++displaced_states_;
  displaced_ = true;
}

bool StateStreamWatch::HandlePayload(const void* data, int size) {
  if (has_published_ && !echo_seen_ && size == static_cast<int>(published_payload_.size()) &&
      std::memcmp(data, published_payload_.data(), published_payload_.size()) == 0) {
    echo_seen_ = true;  // this side's own state, back from the bus
    return true;
  }
  if (wbc::lcmtypes::DecodeMessage(data, size, &state_) != wbc::lcmtypes::DecodeStatus::kOk)
    return false;
  if (state_.session != session_) return true;
  if (authenticator_ != nullptr && !authenticator_->Verify(state_, data, size)) return true;
  // Below the published seq: possibly this side's own earlier state coming
  // back late (fast mode publishes before the copies return); harmless.
  if (has_published_ && state_.seq < published_seq_) return true;
  ++forged_;
  if (!has_published_) {
    if (!has_ahead_ || state_.seq > ahead_seq_) ahead_seq_ = state_.seq;
    has_ahead_ = true;
    return true;
  }
  if (!echo_seen_ && state_.seq >= published_seq_) Displace();
  // Ahead of the next publication (whose seq is above this one's).
  if (state_.seq > published_seq_ && (!has_ahead_ || state_.seq > ahead_seq_)) {
    ahead_seq_ = state_.seq;
    has_ahead_ = true;
  }
  return true;
}

}  // namespace wbc::supervisor
