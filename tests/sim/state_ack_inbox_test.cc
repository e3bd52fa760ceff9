// StateAckInbox: only a decodable acknowledgement of the expected state
// counts; anything else is counted as malformed and changes nothing.

#include <array>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "lcmtypes/lcm_codec.h"
#include "sim/state_ack_inbox.h"

namespace {

std::vector<uint8_t> EncodeAck(int64_t state_seq) {
  wbc::state_ack_t ack{};
  ack.utime = 1000 * state_seq;
  ack.state_seq = state_seq;
  std::vector<uint8_t> buffer;
  REQUIRE(wbc::lcmtypes::EncodeMessage(ack, &buffer) > 0);
  return buffer;
}

int Size(const std::vector<uint8_t>& b) { return static_cast<int>(b.size()); }

}  // namespace

TEST_CASE("the acknowledgement of the expected state, and only it, acks", "[sim]") {
  wbc::sim::StateAckInbox inbox;
  inbox.Expect(7, 7000);
  CHECK_FALSE(inbox.acked());

  const auto earlier = EncodeAck(6);
  CHECK(inbox.HandlePayload(earlier.data(), Size(earlier)));
  CHECK_FALSE(inbox.acked());

  const auto expected = EncodeAck(7);
  CHECK(inbox.HandlePayload(expected.data(), Size(expected)));
  CHECK(inbox.acked());

  // The next state is not acknowledged by the previous acknowledgement.
  inbox.Expect(8, 8000);
  CHECK_FALSE(inbox.acked());
  CHECK(inbox.received() == 2);
  CHECK(inbox.malformed() == 0);
}

TEST_CASE("a payload that is not a state_ack_t is refused and acks nothing", "[sim]") {
  wbc::sim::StateAckInbox inbox;
  inbox.Expect(3, 3000);
  auto payload = EncodeAck(3);
  const std::vector<uint8_t> truncated(payload.begin(), payload.end() - 1);
  CHECK_FALSE(inbox.HandlePayload(truncated.data(), Size(truncated)));
  payload.push_back(0);  // a trailing byte
  CHECK_FALSE(inbox.HandlePayload(payload.data(), Size(payload)));
  CHECK_FALSE(inbox.HandlePayload(nullptr, 0));
  CHECK_FALSE(inbox.acked());
  CHECK(inbox.malformed() == 3);
  CHECK(inbox.received() == 3);
}

TEST_CASE("an acknowledgement of the expected seq with another utime does not ack", "[sim]") {
  // The runner copies seq and utime from the state it handled: another
  // utime is the acknowledgement of another state with that seq (a forgery
  // it took in the real one's place) or a guess.
  wbc::sim::StateAckInbox inbox;
  inbox.Expect(7, 7001);
  const auto other = EncodeAck(7);  // utime 7000
  CHECK(inbox.HandlePayload(other.data(), Size(other)));
  CHECK_FALSE(inbox.acked());
  CHECK(inbox.mismatched() == 1);
}

TEST_CASE("with a key only a signed acknowledgement acks", "[sim][auth]") {
  std::array<uint8_t, wbc::supervisor::CommandKey::kSize> bytes{};
  bytes.fill(7);
  wbc::supervisor::MessageAuthenticator key{wbc::supervisor::CommandKey(bytes)};
  wbc::sim::StateAckInbox inbox(&key);
  inbox.Expect(3, 3000);
  const auto unsigned_ack = EncodeAck(3);
  CHECK(inbox.HandlePayload(unsigned_ack.data(), Size(unsigned_ack)));
  CHECK_FALSE(inbox.acked());
  CHECK(inbox.unauthenticated() == 1);
  wbc::state_ack_t ack{};
  ack.utime = 3000;
  ack.state_seq = 3;
  REQUIRE(key.Sign(&ack));
  std::vector<uint8_t> signed_ack;
  REQUIRE(wbc::lcmtypes::EncodeMessage(ack, &signed_ack) > 0);
  CHECK(inbox.HandlePayload(signed_ack.data(), Size(signed_ack)));
  CHECK(inbox.acked());
}
