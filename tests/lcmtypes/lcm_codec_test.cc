// lcmtypes/lcm_codec.h: whole-payload decoding that never throws, and
// encoding that refuses messages whose arrays disagree with their counts.

#include <cstdint>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "lcmtypes/lcm_codec.h"
#include "tests/lcmtypes/test_messages.h"

namespace {

using wbc::lcmtypes::ArraySizeError;
using wbc::lcmtypes::DecodeMessage;
using wbc::lcmtypes::DecodeStatus;
using wbc::lcmtypes::EncodeMessage;
using namespace wbc::lcmtypes::test;

// Byte offset of robot_state_t.num_joints: fingerprint, utime, seq, session (8 each).
constexpr size_t kNumJointsOffset = 32;

void PutBigEndian32(int32_t value, uint8_t* out) {
  const uint32_t u = static_cast<uint32_t>(value);
  out[0] = static_cast<uint8_t>(u >> 24);
  out[1] = static_cast<uint8_t>(u >> 16);
  out[2] = static_cast<uint8_t>(u >> 8);
  out[3] = static_cast<uint8_t>(u);
}

// A corrupt payload with a valid fingerprint: the hardened generated decoder
// (lcmtypes/harden_cpp.cmake) returns a negative value without throwing, and
// DecodeMessage says kMalformed.
void CheckCorruptRefused(const std::vector<uint8_t>& corrupt) {
  wbc::robot_state_t state = MakeRobotState();
  int used = 0;
  REQUIRE_NOTHROW(used = state.decode(corrupt.data(), 0, static_cast<int>(corrupt.size())));
  CHECK(used < 0);
  DecodeStatus status = DecodeStatus::kOk;
  REQUIRE_NOTHROW(status = DecodeMessage(corrupt.data(), static_cast<int>(corrupt.size()),
                                         &state));
  CHECK(status == DecodeStatus::kMalformed);
}

}  // namespace

TEST_CASE("EncodeMessage then DecodeMessage returns the message", "[lcmtypes][codec]") {
  std::vector<uint8_t> buffer;
  const wbc::robot_state_t state = MakeRobotState();
  const int size = EncodeMessage(state, &buffer);
  REQUIRE(size == state.getEncodedSize());
  REQUIRE(static_cast<int>(buffer.size()) == size);
  wbc::robot_state_t decoded;
  REQUIRE(DecodeMessage(buffer.data(), size, &decoded) == DecodeStatus::kOk);
  RequireEqual(state, decoded);

  const wbc::controller_status_t status = MakeControllerStatus();
  REQUIRE(EncodeMessage(status, &buffer) == status.getEncodedSize());
  wbc::controller_status_t status_decoded;
  REQUIRE(DecodeMessage(buffer.data(), static_cast<int>(buffer.size()),
                        &status_decoded) == DecodeStatus::kOk);
  RequireEqual(status, status_decoded);
}

TEST_CASE("DecodeMessage refuses empty, truncated, foreign and padded payloads",
          "[lcmtypes][codec]") {
  std::vector<uint8_t> buffer;
  REQUIRE(EncodeMessage(MakeJointCommand(), &buffer) > 0);
  const int size = static_cast<int>(buffer.size());
  wbc::joint_command_t command;
  CHECK(DecodeMessage(nullptr, 0, &command) == DecodeStatus::kMalformed);
  CHECK(DecodeMessage(buffer.data(), size - 1, &command) == DecodeStatus::kMalformed);
  CHECK(DecodeMessage(buffer.data(), size / 2, &command) == DecodeStatus::kMalformed);

  wbc::robot_state_t state{};
  CHECK(DecodeMessage(buffer.data(), size, &state) == DecodeStatus::kMalformed);

  buffer.push_back(0);
  CHECK(DecodeMessage(buffer.data(), size + 1, &command) == DecodeStatus::kTrailingBytes);
  CHECK(DecodeMessage(buffer.data(), size, &command) == DecodeStatus::kOk);
}

TEST_CASE("corrupt counts and string lengths are refused, never thrown",
          "[lcmtypes][codec]") {
  std::vector<uint8_t> buffer;
  REQUIRE(EncodeMessage(MakeRobotState(), &buffer) > 0);
  // num_joints: negative, one too many, larger than the payload, and
  // INT32_MIN / INT32_MAX.
  for (int32_t bad : {-1, -1000000, kNumJoints + 1, 1 << 20, INT32_MIN, INT32_MAX}) {
    std::vector<uint8_t> corrupt = buffer;
    PutBigEndian32(bad, corrupt.data() + kNumJointsOffset);
    INFO("num_joints on the wire: " << bad);
    CheckCorruptRefused(corrupt);
  }
  // The first joint name's length follows num_joints. It counts the NUL, so
  // 0 is invalid; INT32_MIN made lcm-gen's `len - 1` overflow.
  for (int32_t bad : {0, -7, INT32_MIN, INT32_MAX}) {
    std::vector<uint8_t> corrupt = buffer;
    PutBigEndian32(bad, corrupt.data() + kNumJointsOffset + 4);
    INFO("joint_name[0] length on the wire: " << bad);
    CheckCorruptRefused(corrupt);
  }
}

TEST_CASE("ArraySizeError finds every array that disagrees with its count",
          "[lcmtypes][codec]") {
  CHECK(ArraySizeError(MakeWrench(0)) == nullptr);
  CHECK(ArraySizeError(MakeRobotState()) == nullptr);
  CHECK(ArraySizeError(MakeJointCommand()) == nullptr);
  CHECK(ArraySizeError(MakeTaskReference()) == nullptr);
  CHECK(ArraySizeError(MakeControllerStatus()) == nullptr);

  {
    wbc::robot_state_t s = MakeRobotState();
    s.tau.pop_back();
    CHECK(ArraySizeError(s) != nullptr);
    s = MakeRobotState();
    s.num_wrenches += 1;
    CHECK(ArraySizeError(s) != nullptr);
    s = MakeRobotState();
    s.num_joints = -1;
    s.joint_name.clear();
    s.q.clear();
    s.qd.clear();
    s.tau.clear();
    CHECK(ArraySizeError(s) != nullptr);
  }
  {
    wbc::joint_command_t c = MakeJointCommand();
    c.kd.push_back(1.0);
    CHECK(ArraySizeError(c) != nullptr);
    c = MakeJointCommand();
    c.auth_tag_size = 32;  // a count without its tag
    CHECK(ArraySizeError(c) != nullptr);
  }
  {
    wbc::task_reference_t r = MakeTaskReference();
    r.value.clear();
    CHECK(ArraySizeError(r) != nullptr);
  }
  {
    wbc::controller_status_t st = MakeControllerStatus();
    st.level_iterations.pop_back();
    CHECK(ArraySizeError(st) != nullptr);
    st = MakeControllerStatus();
    st.tau_max.pop_back();
    CHECK(ArraySizeError(st) != nullptr);
    st = MakeControllerStatus();
    st.torque_row.pop_back();
    CHECK(ArraySizeError(st) != nullptr);
    st = MakeControllerStatus();
    st.constraint_binding.push_back(1);
    CHECK(ArraySizeError(st) != nullptr);
    st = MakeControllerStatus();
    st.task_error.push_back(0.0);
    CHECK(ArraySizeError(st) != nullptr);
    st = MakeControllerStatus();
    st.reference_error.pop_back();  // an acknowledgement without its reason
    CHECK(ArraySizeError(st) != nullptr);
    st = MakeControllerStatus();
    st.num_references = 3;
    CHECK(ArraySizeError(st) != nullptr);
    st = MakeControllerStatus();
    st.fault_count.pop_back();  // a kind without its count
    CHECK(ArraySizeError(st) != nullptr);
    st = MakeControllerStatus();
    st.num_recent_faults = 2;
    CHECK(ArraySizeError(st) != nullptr);
  }
}

TEST_CASE("EncodeMessage refuses a message whose arrays are short", "[lcmtypes][codec]") {
  wbc::joint_command_t c = MakeJointCommand();
  c.q_ref.pop_back();  // the generated encode() would read past the vector
  std::vector<uint8_t> buffer(3, 0xAB);
  CHECK(EncodeMessage(c, &buffer) == -1);
  CHECK(buffer == std::vector<uint8_t>(3, 0xAB));
}
