// Every wbc LCM type survives the generated encode/decode field by field, and
// a truncated or foreign buffer is refused with a negative return.

#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "lcmtypes/lcm_codec.h"
#include "tests/lcmtypes/test_messages.h"

namespace {

using namespace wbc::lcmtypes::test;

template <class Msg>
std::vector<uint8_t> Encode(const Msg& msg) {
  const int size = msg.getEncodedSize();
  REQUIRE(size > 8);  // at least the fingerprint and one field
  std::vector<uint8_t> buffer(static_cast<size_t>(size));
  REQUIRE(msg.encode(buffer.data(), 0, size) == size);
  return buffer;
}

// Encodes `original`, decodes it into a fresh message and into `reused` (a
// message already holding other data, as a receiver reuses one), and
// compares both with the original field by field.
template <class Msg>
void CheckRoundTrip(const Msg& original, Msg reused) {
  const std::vector<uint8_t> buffer = Encode(original);
  const int size = static_cast<int>(buffer.size());

  Msg fresh;
  REQUIRE(fresh.decode(buffer.data(), 0, size) == size);
  RequireEqual(original, fresh);

  REQUIRE(reused.decode(buffer.data(), 0, size) == size);
  RequireEqual(original, reused);

  // Encoding is deterministic: the decoded message encodes to the same bytes.
  CHECK(Encode(fresh) == buffer);
}

// Every proper prefix of a valid encoding decodes to a negative value; run
// under the sanitizer build (WBC_SANITIZE=ON) this also proves no read past
// the prefix, because each prefix is copied into a buffer of exactly its size.
template <class Msg>
void CheckTruncationRefused(const Msg& original) {
  const std::vector<uint8_t> buffer = Encode(original);
  for (size_t len = 0; len < buffer.size(); ++len) {
    std::vector<uint8_t> prefix(buffer.begin(), buffer.begin() + len);
    Msg decoded;
    INFO("prefix of " << len << " of " << buffer.size() << " bytes");
    REQUIRE(decoded.decode(prefix.data(), 0, static_cast<int>(len)) < 0);
  }
}

template <class Wrong, class Msg>
void CheckForeignRefused(const Msg& original) {
  const std::vector<uint8_t> buffer = Encode(original);
  Wrong decoded;
  CHECK(decoded.decode(buffer.data(), 0, static_cast<int>(buffer.size())) < 0);
}

}  // namespace

TEST_CASE("wrench_t round-trips", "[lcmtypes]") {
  wbc::wrench_t other = MakeWrench(5);
  other.frame = "a much longer frame name than the original one";
  CheckRoundTrip(MakeWrench(0), other);
  CheckTruncationRefused(MakeWrench(1));
}

TEST_CASE("robot_state_t round-trips with several joints and wrenches", "[lcmtypes]") {
  const wbc::robot_state_t state = MakeRobotState();
  REQUIRE(state.num_joints >= 3);
  REQUIRE(state.num_wrenches >= 2);
  wbc::robot_state_t other = MakeRobotState();
  other.num_joints = 1;  // fewer joints and wrenches than the original
  other.joint_name.resize(1);
  other.q.resize(1);
  other.qd.resize(1);
  other.tau.resize(1);
  other.num_wrenches = 0;
  other.wrenches.clear();
  CheckRoundTrip(state, other);
  CheckTruncationRefused(state);
}

TEST_CASE("robot_state_t with no joints and no wrenches round-trips", "[lcmtypes]") {
  wbc::robot_state_t empty;
  empty.utime = 1;
  empty.seq = 2;
  empty.num_joints = 0;
  empty.num_wrenches = 0;
  for (int i = 0; i < 3; ++i) {
    empty.base_position[i] = 0.0;
    empty.base_linear_velocity[i] = 0.0;
    empty.base_angular_velocity[i] = 0.0;
  }
  empty.base_orientation[0] = 1.0;
  for (int i = 1; i < 4; ++i) empty.base_orientation[i] = 0.0;
  CheckRoundTrip(empty, MakeRobotState());
}

TEST_CASE("joint_command_t round-trips", "[lcmtypes]") {
  wbc::joint_command_t other = MakeJointCommand();
  other.num_joints = 0;  // no joints: every array empty
  other.joint_name.clear();
  other.q_ref.clear();
  other.qd_ref.clear();
  other.tau_ff.clear();
  other.kp.clear();
  other.kd.clear();
  other.auth_tag_size = 0;  // unsigned
  other.auth_tag.clear();
  CheckRoundTrip(MakeJointCommand(), other);
  CheckTruncationRefused(MakeJointCommand());
}

TEST_CASE("task_reference_t round-trips", "[lcmtypes]") {
  wbc::task_reference_t other = MakeTaskReference();
  other.task = "";
  other.active = false;
  CheckRoundTrip(MakeTaskReference(), other);
  CheckTruncationRefused(MakeTaskReference());
}

TEST_CASE("controller_status_t round-trips, with and without a fault", "[lcmtypes]") {
  const wbc::controller_status_t status = MakeControllerStatus();
  CheckRoundTrip(status, wbc::controller_status_t());
  CheckTruncationRefused(status);

  wbc::controller_status_t no_fault = status;
  no_fault.fault = "";
  no_fault.relaxed = false;
  CheckRoundTrip(no_fault, status);

  // Most statuses acknowledge no reference.
  wbc::controller_status_t no_references = status;
  no_references.num_references = 0;
  no_references.reference_utime.clear();
  no_references.reference_task.clear();
  no_references.reference_accepted.clear();
  no_references.reference_error.clear();
  no_references.references_unreported = 0;
  CheckRoundTrip(no_references, status);
}

TEST_CASE("state_ack_t round-trips", "[lcmtypes]") {
  wbc::state_ack_t other{};
  other.state_seq = -1;
  CheckRoundTrip(MakeStateAck(), other);
  CheckTruncationRefused(MakeStateAck());
}

TEST_CASE("estop_t round-trips", "[lcmtypes]") {
  wbc::estop_t other{};
  other.action = wbc::estop_t::ACTION_RESET;
  other.reason = "";
  CheckRoundTrip(MakeEstop(), other);
  CheckTruncationRefused(MakeEstop());
  CHECK(wbc::estop_t::ACTION_STOP == 1);
  CHECK(wbc::estop_t::ACTION_RESET == 2);
}

TEST_CASE("supervisor_status_t round-trips", "[lcmtypes]") {
  wbc::supervisor_status_t s{};
  s.utime = 1700000000523456LL;
  s.mode = wbc::supervisor_status_t::MODE_ESTOP;
  s.commands = 1000;
  s.rejected = 7;
  s.foreign = 3;
  s.ignored = 2;
  s.unauthenticated = 4;
  s.replayed = 6;
  s.clamped_commands = 5;
  s.clamped_joints = 9;
  s.expired_periods = 1;
  s.estops = 1;
  std::vector<uint8_t> bytes;
  REQUIRE(wbc::lcmtypes::EncodeMessage(s, &bytes) > 0);
  wbc::supervisor_status_t back{};
  REQUIRE(wbc::lcmtypes::DecodeMessage(bytes.data(), static_cast<int>(bytes.size()), &back) ==
          wbc::lcmtypes::DecodeStatus::kOk);
  CHECK(back.mode == s.mode);
  CHECK(back.foreign == 3);
  CHECK(back.unauthenticated == 4);
  CHECK(back.replayed == 6);
  CHECK(back.clamped_joints == 9);
  CHECK(back.estops == 1);
  CHECK(wbc::supervisor_status_t::MODE_ESTOP == 7);
}

TEST_CASE("a buffer of another type is refused by its fingerprint", "[lcmtypes]") {
  CheckForeignRefused<wbc::joint_command_t>(MakeRobotState());
  CheckForeignRefused<wbc::robot_state_t>(MakeJointCommand());
  CheckForeignRefused<wbc::controller_status_t>(MakeTaskReference());
  CheckForeignRefused<wbc::task_reference_t>(MakeControllerStatus());
  CheckForeignRefused<wbc::wrench_t>(MakeRobotState());
  CheckForeignRefused<wbc::state_ack_t>(MakeJointCommand());
  CheckForeignRefused<wbc::joint_command_t>(MakeStateAck());
  CheckForeignRefused<wbc::estop_t>(MakeStateAck());
  CheckForeignRefused<wbc::state_ack_t>(MakeEstop());
}

TEST_CASE("protocol constants have the documented values", "[lcmtypes]") {
  // Peers in other languages hard-code these numbers; changing one is a
  // protocol change, not a refactor.
  CHECK(wbc::joint_command_t::MODE_HOLD == 0);
  CHECK(wbc::joint_command_t::MODE_TRACK == 1);
  CHECK(wbc::joint_command_t::MODE_DAMP == 2);
  CHECK(wbc::task_reference_t::KIND_POSE == 0);
  CHECK(wbc::task_reference_t::KIND_TRAJECTORY == 1);
  CHECK(wbc::task_reference_t::KIND_POSTURE == 2);
  CHECK(wbc::task_reference_t::KIND_ACTIVATION == 3);
  CHECK(wbc::task_reference_t::KIND_GAINS == 4);
  CHECK(wbc::task_reference_t::KIND_TORQUE_LIMIT == 5);
  CHECK(wbc::task_reference_t::PROFILE_LINEAR == 0);
  CHECK(wbc::task_reference_t::PROFILE_MINIMUM_JERK == 1);
  CHECK(wbc::controller_status_t::STATUS_SOLVED == 0);
  CHECK(wbc::controller_status_t::STATUS_RELAXED == 1);
  CHECK(wbc::controller_status_t::STATUS_INFEASIBLE == 2);
  CHECK(wbc::controller_status_t::STATUS_MAX_ITER == 3);
  CHECK(wbc::controller_status_t::STATUS_ERROR == 4);
  CHECK(wbc::controller_status_t::STATUS_STALE_STATE == 5);
}
