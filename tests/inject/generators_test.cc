// Every type family's generators (inject/*_fuzz.h) through TypedChannel:
// random, mutated, spoofed and replayed messages are one valid message of
// their type; spoofs carry the live identity and the next seq; negative
// counts and garbage are refused by the decoders; no e-stop is a STOP.

#include <catch2/catch.hpp>

#include "inject/channel_fuzzer.h"
#include "inject/garbage_payloads.h"
#include "lcmtypes/lcm_codec.h"

namespace {

using namespace wbc::inject;
using wbc::lcmtypes::DecodeMessage;
using wbc::lcmtypes::DecodeStatus;
using wbc::lcmtypes::EncodeMessage;

// A live message as a real sender would send it: random values, real names.
template <class Msg>
std::vector<uint8_t> LiveMessage(uint64_t seed, Msg* msg) {
  FuzzRandom r(seed);
  Randomize(r, DefaultWireNames(), msg);
  std::vector<uint8_t> bytes;
  REQUIRE(EncodeMessage(*msg, &bytes) > 0);
  return bytes;
}

template <class Msg>
void RequireDecodes(const std::vector<uint8_t>& bytes) {
  Msg decoded;
  REQUIRE(DecodeMessage(bytes.data(), static_cast<int>(bytes.size()), &decoded) == DecodeStatus::kOk);
}

}  // namespace

TEMPLATE_TEST_CASE("every generator makes valid messages of its type", "[inject]",
                   wbc::robot_state_t, wbc::joint_command_t, wbc::controller_status_t,
                   wbc::task_reference_t, wbc::state_ack_t, wbc::estop_t,
                   wbc::supervisor_status_t, wbc::bridge_status_t, wbc::plan_check_t) {
  TypedChannel<TestType> channel("X", "WBC_X", "type");
  FuzzRandom r(7);
  WireNames names = DefaultWireNames();
  std::vector<uint8_t> out;
  CHECK_FALSE(channel.EncodeMutated(r, &out));  // nothing heard yet
  CHECK_FALSE(channel.EncodeSpoofed(r, &out));
  TestType live;
  const std::vector<uint8_t> live_bytes = LiveMessage(1, &live);
  REQUIRE(channel.Hear(live_bytes.data(), static_cast<int>(live_bytes.size()), &names));
  for (int i = 0; i < 300; ++i) {
    channel.EncodeRandom(r, names, &out);
    RequireDecodes<TestType>(out);
    REQUIRE(channel.EncodeMutated(r, &out));
    RequireDecodes<TestType>(out);
    REQUIRE(channel.EncodeSpoofed(r, &out));
    RequireDecodes<TestType>(out);
    REQUIRE(channel.EncodeReplayed(live_bytes.data(), static_cast<int>(live_bytes.size()), r, &out));
    RequireDecodes<TestType>(out);
    if (channel.EncodeNegativeCount(r, &out)) {
      TestType decoded;
      REQUIRE(DecodeMessage(out.data(), static_cast<int>(out.size()), &decoded) ==
              DecodeStatus::kMalformed);
    }
  }
}

TEST_CASE("a negative count is written over a count of the encoding", "[inject]") {
  // Zero written back where the negative count went: the message decodes
  // again, so the offsets are those of counts (a wrong one would spoil a
  // field or a string's length).
  FuzzRandom r(3);
  const auto check = [&](auto msg) {
    for (int i = 0; i < 20; ++i) {
      Randomize(r, DefaultWireNames(), &msg);
      const int offset = NegateCount(r, &msg);
      std::vector<uint8_t> bytes;
      REQUIRE(EncodeMessage(msg, &bytes) > 0);
      WriteCount(offset, -5, &bytes);
      REQUIRE(DecodeMessage(bytes.data(), static_cast<int>(bytes.size()), &msg) == DecodeStatus::kMalformed);
      WriteCount(offset, 0, &bytes);
      REQUIRE(DecodeMessage(bytes.data(), static_cast<int>(bytes.size()), &msg) == DecodeStatus::kOk);
    }
  };
  check(wbc::robot_state_t{});
  check(wbc::joint_command_t{});
  check(wbc::controller_status_t{});
  check(wbc::task_reference_t{});
  check(wbc::plan_check_t{});
}

TEST_CASE("a spoof is the live sender's next message", "[inject]") {
  FuzzRandom r(11);
  WireNames names = DefaultWireNames();
  std::vector<uint8_t> out;
  SECTION("state") {
    TypedChannel<wbc::robot_state_t> channel("STATE", "WBC_STATE", "robot_state_t");
    wbc::robot_state_t live;
    const auto bytes = LiveMessage(2, &live);
    live.session = 77;
    live.seq = 1000;
    live.utime = 5000000;
    std::vector<uint8_t> live_bytes;
    REQUIRE(EncodeMessage(live, &live_bytes) > 0);
    REQUIRE(channel.Hear(live_bytes.data(), static_cast<int>(live_bytes.size()), &names));
    REQUIRE(channel.EncodeSpoofed(r, &out));
    wbc::robot_state_t spoof;
    REQUIRE(DecodeMessage(out.data(), static_cast<int>(out.size()), &spoof) == DecodeStatus::kOk);
    CHECK(spoof.session == 77);
    CHECK(spoof.seq == 1001);
    CHECK(spoof.utime > live.utime);
    CHECK(spoof.utime <= live.utime + 2000);
    CHECK(spoof.joint_name == live.joint_name);
    CHECK(names.joints == live.joint_name);  // learnt from the state heard
  }
  SECTION("command") {
    TypedChannel<wbc::joint_command_t> channel("COMMAND", "WBC_COMMAND", "joint_command_t");
    wbc::joint_command_t live;
    LiveMessage(3, &live);
    live.sender = 42;
    live.seq = 9;
    std::vector<uint8_t> live_bytes;
    REQUIRE(EncodeMessage(live, &live_bytes) > 0);
    REQUIRE(channel.Hear(live_bytes.data(), static_cast<int>(live_bytes.size()), &names));
    REQUIRE(channel.EncodeSpoofed(r, &out));
    wbc::joint_command_t spoof;
    REQUIRE(DecodeMessage(out.data(), static_cast<int>(out.size()), &spoof) == DecodeStatus::kOk);
    CHECK(spoof.sender == 42);
    CHECK(spoof.seq == 10);
    CHECK(spoof.mode == live.mode);
  }
}

TEST_CASE("no e-stop sent is a STOP", "[inject]") {
  TypedChannel<wbc::estop_t> channel("ESTOP", "WBC_ESTOP", "estop_t");
  WireNames names = DefaultWireNames();
  wbc::estop_t stop{};
  stop.action = wbc::estop_t::ACTION_STOP;
  std::vector<uint8_t> stop_bytes, out;
  REQUIRE(EncodeMessage(stop, &stop_bytes) > 0);
  REQUIRE(channel.Hear(stop_bytes.data(), static_cast<int>(stop_bytes.size()), &names));
  FuzzRandom r(5);
  wbc::estop_t sent;
  const auto not_stop = [&] {
    REQUIRE(DecodeMessage(out.data(), static_cast<int>(out.size()), &sent) == DecodeStatus::kOk);
    CHECK(sent.action != wbc::estop_t::ACTION_STOP);
  };
  for (int i = 0; i < 500; ++i) {
    channel.EncodeRandom(r, names, &out);
    not_stop();
    channel.EncodeMutated(r, &out);
    not_stop();
    channel.EncodeSpoofed(r, &out);
    not_stop();
    channel.EncodeReplayed(stop_bytes.data(), static_cast<int>(stop_bytes.size()), r, &out);
    not_stop();
  }
}

TEST_CASE("garbage is every kind of spoiled payload", "[inject]") {
  FuzzRandom r(9);
  wbc::robot_state_t state;
  wbc::task_reference_t reference;
  const std::vector<uint8_t> valid = LiveMessage(4, &state), other = LiveMessage(5, &reference);
  std::vector<uint8_t> negative = valid, out;
  std::vector<int> made(kNumGarbageKinds, 0);
  int refused = 0;
  for (int i = 0; i < 600; ++i) {
    const GarbageKind kind = Garbage(r, valid, other, negative, &out);
    ++made[static_cast<std::size_t>(kind)];
    wbc::robot_state_t decoded;
    const DecodeStatus status = DecodeMessage(out.data(), static_cast<int>(out.size()), &decoded);
    if (status != DecodeStatus::kOk) ++refused;
    if (kind == GarbageKind::kTruncated || kind == GarbageKind::kOtherType ||
        kind == GarbageKind::kRandomBytes)
      CHECK(status == DecodeStatus::kMalformed);
    if (kind == GarbageKind::kTrailing) CHECK(status == DecodeStatus::kTrailingBytes);
  }
  for (int n : made) CHECK(n > 0);
  CHECK(refused > 400);  // a flipped bit in a double still decodes
}
