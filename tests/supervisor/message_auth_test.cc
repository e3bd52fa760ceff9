// MessageAuthenticator: the tag is crypto_auth over the encoding with an
// empty tag (the documented wire format), it verifies over the bytes as
// received, and any changed byte, another key or no tag is refused; signing
// and verifying allocate nothing once warm.

#include <sodium.h>

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <vector>

#include "lcmtypes/lcm_codec.h"
#include "supervisor/message_auth.h"
#include "tests/support/bus_fixtures.h"
#include "tests/support/malloc_counter.h"

namespace {

using wbc::supervisor::MessageAuthenticator;
using wbc::supervisor::CommandKey;

CommandKey Key(uint8_t fill) {
  std::array<uint8_t, CommandKey::kSize> bytes{};
  bytes.fill(fill);
  bytes[0] = 0x42;
  return CommandKey(bytes);
}

wbc::joint_command_t Command() {
  auto cmd = wbc::test::MakeCommand(wbc::test::UrdfJointNames(), 0.1, 300.0, 5.0);
  cmd.seq = 17;
  cmd.state_seq = 1234;
  cmd.sender = -5;
  return cmd;
}

std::vector<uint8_t> Encode(const wbc::joint_command_t& cmd) {
  std::vector<uint8_t> bytes;
  REQUIRE(wbc::lcmtypes::EncodeMessage(cmd, &bytes) > 0);
  return bytes;
}

// Decodes `bytes` and verifies them; false when they do not decode.
bool DecodesAndVerifies(const MessageAuthenticator& auth, const std::vector<uint8_t>& bytes,
                        wbc::joint_command_t* scratch) {
  const int size = static_cast<int>(bytes.size());
  return wbc::lcmtypes::DecodeMessage(bytes.data(), size, scratch) ==
             wbc::lcmtypes::DecodeStatus::kOk &&
         auth.Verify(*scratch, bytes.data(), size);
}

}  // namespace

TEST_CASE("Sign: the tag is crypto_auth over the encoding with an empty tag",
          "[supervisor][auth]") {
  MessageAuthenticator auth(Key(1));
  wbc::joint_command_t cmd = Command();
  const std::vector<uint8_t> unsigned_bytes = Encode(cmd);  // auth_tag_size 0
  REQUIRE(auth.Sign(&cmd));
  CHECK(cmd.auth_tag_size == crypto_auth_BYTES);
  REQUIRE(cmd.auth_tag.size() == crypto_auth_BYTES);
  std::array<uint8_t, crypto_auth_BYTES> expected{};
  REQUIRE(sodium_init() >= 0);
  crypto_auth(expected.data(), unsigned_bytes.data(), unsigned_bytes.size(), Key(1).data());
  CHECK(std::vector<uint8_t>(expected.begin(), expected.end()) == cmd.auth_tag);
  // The signed encoding: the unsigned one up to auth_tag_size, then 32 and the tag.
  const std::vector<uint8_t> signed_bytes = Encode(cmd);
  REQUIRE(signed_bytes.size() == unsigned_bytes.size() + crypto_auth_BYTES);
  CHECK(std::equal(unsigned_bytes.begin(), unsigned_bytes.end() - 4, signed_bytes.begin()));
  // Signing again (a tag already there) gives the same tag.
  const std::vector<uint8_t> tag = cmd.auth_tag;
  REQUIRE(auth.Sign(&cmd));
  CHECK(cmd.auth_tag == tag);
}

TEST_CASE("Verify: a signed command round-trips, another key or no tag does not",
          "[supervisor][auth]") {
  MessageAuthenticator auth(Key(1)), other(Key(2));
  wbc::joint_command_t cmd = Command(), decoded;
  const std::vector<uint8_t> unsigned_bytes = Encode(cmd);
  CHECK_FALSE(DecodesAndVerifies(auth, unsigned_bytes, &decoded));
  REQUIRE(auth.Sign(&cmd));
  const std::vector<uint8_t> bytes = Encode(cmd);
  CHECK(DecodesAndVerifies(auth, bytes, &decoded));
  CHECK_FALSE(DecodesAndVerifies(other, bytes, &decoded));
  // A tag of the wrong size, even one starting with the right bytes.
  cmd.auth_tag.pop_back();
  cmd.auth_tag_size -= 1;
  CHECK_FALSE(DecodesAndVerifies(auth, Encode(cmd), &decoded));
}

TEST_CASE("Verify: a flipped bit in any byte of the command or its tag is refused",
          "[supervisor][auth]") {
  MessageAuthenticator auth(Key(1));
  wbc::joint_command_t cmd = Command(), decoded;
  REQUIRE(auth.Sign(&cmd));
  const std::vector<uint8_t> bytes = Encode(cmd);
  int accepted = 0, decodable = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (uint8_t bit : {0x01, 0x80}) {
      std::vector<uint8_t> changed = bytes;
      changed[i] ^= bit;
      const int size = static_cast<int>(changed.size());
      if (wbc::lcmtypes::DecodeMessage(changed.data(), size, &decoded) !=
          wbc::lcmtypes::DecodeStatus::kOk)
        continue;
      ++decodable;
      if (auth.Verify(decoded, changed.data(), size)) {
        ++accepted;
        UNSCOPED_INFO("accepted with byte " << i << " ^ " << int(bit));
      }
    }
  }
  CHECK(accepted == 0);
  // Most changes decode (values, names, the tag): the tag, not the decoder,
  // refused them. Among them the strings' terminators, which the decoder
  // does not check.
  CHECK(decodable > static_cast<int>(bytes.size()));
}

TEST_CASE("Sign refuses a command whose arrays do not match their counts",
          "[supervisor][auth]") {
  MessageAuthenticator auth(Key(1));
  wbc::joint_command_t cmd = Command();
  cmd.kd.pop_back();
  CHECK_FALSE(auth.Sign(&cmd));
  CHECK(cmd.auth_tag_size == 0);
  CHECK(cmd.auth_tag.empty());
}

TEST_CASE("Sign and Verify allocate nothing once warm", "[supervisor][auth]") {
  MessageAuthenticator auth(Key(1));
  wbc::joint_command_t cmd = Command(), decoded;
  REQUIRE(auth.Sign(&cmd));  // warm: the scratch encoding and the tag's vector
  const std::vector<uint8_t> bytes = Encode(cmd);
  REQUIRE(DecodesAndVerifies(auth, bytes, &decoded));
  bool verified = false;
  const long allocations = wbc::test::CountAllocations([&] {
    for (int i = 0; i < 100; ++i) {
      cmd.seq += 1;
      verified = auth.Sign(&cmd) && auth.Verify(decoded, bytes.data(), static_cast<int>(bytes.size()));
    }
  });
  CHECK(verified);
  CHECK(allocations == 0);
}

// Every tagged type is signed and verified alike: the robot side's states,
// the daemon's statuses, the references and the runner's acknowledgements.
template <class Msg>
void CheckSignedType(Msg msg) {
  MessageAuthenticator key(Key(1)), other(Key(2));
  REQUIRE(key.Sign(&msg));
  CHECK(msg.auth_tag_size == MessageAuthenticator::kTagSize);
  std::vector<uint8_t> bytes;
  REQUIRE(wbc::lcmtypes::EncodeMessage(msg, &bytes) > 0);
  Msg decoded{};
  REQUIRE(wbc::lcmtypes::DecodeMessage(bytes.data(), static_cast<int>(bytes.size()), &decoded) ==
          wbc::lcmtypes::DecodeStatus::kOk);
  CHECK(key.Verify(decoded, bytes.data(), static_cast<int>(bytes.size())));
  CHECK_FALSE(other.Verify(decoded, bytes.data(), static_cast<int>(bytes.size())));
  // A changed byte before the tag (past the fingerprint): refused.
  for (std::size_t i = 8; i + MessageAuthenticator::kTagSize + 4 < bytes.size(); i += 7) {
    std::vector<uint8_t> flipped = bytes;
    flipped[i] ^= 0x01;
    Msg m{};
    if (wbc::lcmtypes::DecodeMessage(flipped.data(), static_cast<int>(flipped.size()), &m) !=
        wbc::lcmtypes::DecodeStatus::kOk)
      continue;
    INFO("byte " << i);
    CHECK_FALSE(key.Verify(m, flipped.data(), static_cast<int>(flipped.size())));
  }
  // EncodeSigned gives the same bytes as Sign then EncodeMessage, in one
  // encoding; a message already tagged is refused.
  Msg untagged = msg;
  untagged.auth_tag_size = 0;
  untagged.auth_tag.clear();
  std::vector<uint8_t> once;
  CHECK(key.EncodeSigned(untagged, &once) == static_cast<int>(bytes.size()));
  CHECK(once == bytes);
  CHECK(key.EncodeSigned(msg, &once) == -1);
  // Unsigned: refused.
  Msg unsigned_msg = msg;
  unsigned_msg.auth_tag_size = 0;
  unsigned_msg.auth_tag.clear();
  REQUIRE(wbc::lcmtypes::EncodeMessage(unsigned_msg, &bytes) > 0);
  CHECK_FALSE(key.Verify(unsigned_msg, bytes.data(), static_cast<int>(bytes.size())));
}

TEST_CASE("States, statuses, references and acknowledgements are signed and verified as commands are",
          "[supervisor][auth]") {
  wbc::robot_state_t state{};
  state.seq = 3;
  state.session = 11;
  state.num_joints = 1;
  state.joint_name = {"LKneeSag"};
  state.q = {0.3};
  state.qd = {0.0};
  state.tau = {1.0};
  CheckSignedType(state);
  wbc::task_reference_t reference{};
  reference.task = "left_wrist";
  reference.utime = 99;
  reference.position[2] = 0.5;
  CheckSignedType(reference);
  wbc::controller_status_t status{};
  status.sender = 5;
  status.state_seq = 3;
  status.fault = "none";
  CheckSignedType(status);
  wbc::state_ack_t ack{};
  ack.state_seq = 3;
  ack.utime = 1000;
  CheckSignedType(ack);
}
