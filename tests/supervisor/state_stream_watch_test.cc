// StateStreamWatch: which states of its own session the robot side did not
// publish, and whether one of them was ahead of its publication on the bus
// (the published state displaced).

#include "supervisor/state_stream_watch.h"

#include <array>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "lcmtypes/lcm_codec.h"

namespace wbc::supervisor {
namespace {

constexpr int64_t kSession = 0x5e55;

std::vector<uint8_t> Encode(int64_t session, int64_t seq, int64_t utime) {
  wbc::robot_state_t s{};
  s.session = session;
  s.seq = seq;
  s.utime = utime;
  s.base_orientation[0] = 1.0;
  std::vector<uint8_t> out;
  REQUIRE(wbc::lcmtypes::EncodeMessage(s, &out) > 0);
  return out;
}

bool Hear(StateStreamWatch& w, const std::vector<uint8_t>& p) {
  return w.HandlePayload(p.data(), static_cast<int>(p.size()));
}

TEST_CASE("StateStreamWatch: its own states coming back are no forgery", "[supervisor]") {
  StateStreamWatch w(kSession);
  for (int64_t seq = 0; seq < 3; ++seq) {
    const auto mine = Encode(kSession, seq, 1000 * seq);
    w.Published(seq, mine);
    CHECK(Hear(w, mine));
    CHECK_FALSE(w.displaced());
  }
  // Another session's states, and garbage, are none of its business.
  CHECK(Hear(w, Encode(77, 100, 5000)));
  const uint8_t junk[3] = {1, 2, 3};
  CHECK_FALSE(w.HandlePayload(junk, 3));
  CHECK(w.forged() == 0);
  CHECK(w.displaced_states() == 0);
}

TEST_CASE("StateStreamWatch: a forgery of the next seq heard before the publication displaces it",
          "[supervisor]") {
  StateStreamWatch w(kSession);
  const auto s0 = Encode(kSession, 0, 0);
  w.Published(0, s0);
  CHECK(Hear(w, s0));
  // The forger, having heard state 0, sends "state 1" before the sim does.
  CHECK(Hear(w, Encode(kSession, 1, 1500)));
  CHECK(w.forged() == 1);
  CHECK_FALSE(w.displaced());  // state 0 was out first
  w.Published(1, Encode(kSession, 1, 1000));
  CHECK(w.displaced());
  CHECK(w.displaced_states() == 1);
}

TEST_CASE("StateStreamWatch: a forgery between the publication and its copy displaces it",
          "[supervisor]") {
  StateStreamWatch w(kSession);
  const auto s5 = Encode(kSession, 5, 5000);
  w.Published(5, s5);
  CHECK(Hear(w, Encode(kSession, 5, 5001)));  // same seq, other bytes: ahead of the copy
  CHECK(w.displaced());
  CHECK(Hear(w, s5));
  // After the copy came back, a forgery of the same seq is behind it.
  const auto s6 = Encode(kSession, 6, 6000);
  w.Published(6, s6);
  CHECK(Hear(w, s6));
  CHECK(Hear(w, Encode(kSession, 6, 6001)));
  CHECK_FALSE(w.displaced());
  // Below the published seq: possibly its own state, late; not counted.
  CHECK(Hear(w, Encode(kSession, 2, 2000)));
  CHECK(w.forged() == 2);
}

TEST_CASE("StateStreamWatch: a forgery far ahead displaces every state until one is answered",
          "[supervisor]") {
  StateStreamWatch w(kSession);
  const auto s0 = Encode(kSession, 0, 0);
  w.Published(0, s0);
  CHECK(Hear(w, s0));
  CHECK(Hear(w, Encode(kSession, INT64_MAX, 100)));
  w.Published(1, Encode(kSession, 1, 1000));
  CHECK(w.displaced());
  w.Published(2, Encode(kSession, 2, 2000));
  CHECK(w.displaced());
  // State 2 was answered all the same: the forgery was refused.
  w.Answered();
  w.Published(3, Encode(kSession, 3, 3000));
  CHECK_FALSE(w.displaced());
  CHECK(w.displaced_states() == 2);
}

TEST_CASE("StateStreamWatch with a key: an unsigned forgery displaces nothing", "[supervisor][auth]") {
  std::array<uint8_t, CommandKey::kSize> bytes{};
  bytes.fill(9);
  const MessageAuthenticator key{CommandKey(bytes)};
  StateStreamWatch w(kSession, &key);
  const auto s0 = Encode(kSession, 0, 0);
  w.Published(0, s0);
  CHECK(Hear(w, s0));
  CHECK(Hear(w, Encode(kSession, 1, 1500)));  // unsigned: no receiver with the key takes it
  w.Published(1, Encode(kSession, 1, 1000));
  CHECK(w.forged() == 0);
  CHECK_FALSE(w.displaced());
}

}  // namespace
}  // namespace wbc::supervisor
