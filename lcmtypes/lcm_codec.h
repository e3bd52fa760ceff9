#pragma once
// Pure, network-free encode/decode of the wbc LCM types (no lcm::LCM, no
// sockets): the one place where a raw payload becomes a message and back.
// Include as "lcmtypes/lcm_codec.h"; link `wbc_lcmtypes`.

#include <cstdint>
#include <exception>
#include <vector>

#include "wbc/bridge_status_t.hpp"
#include "wbc/plan_check_t.hpp"
#include "wbc/controller_status_t.hpp"
#include "wbc/estop_t.hpp"
#include "wbc/joint_command_t.hpp"
#include "wbc/robot_state_t.hpp"
#include "wbc/state_ack_t.hpp"
#include "wbc/supervisor_status_t.hpp"
#include "wbc/task_reference_t.hpp"
#include "wbc/wrench_t.hpp"

namespace wbc {
namespace lcmtypes {

// Result of DecodeMessage.
enum class DecodeStatus {
  kOk,             // the whole payload was one valid message of the type
  kMalformed,      // truncated, wrong type (fingerprint), or corrupt counts
  kTrailingBytes,  // a valid message followed by extra bytes
};

// Name of a DecodeStatus, for logs and fault strings.
inline const char* DecodeStatusName(DecodeStatus status) noexcept {
  switch (status) {
    case DecodeStatus::kOk: return "ok";
    case DecodeStatus::kMalformed: return "malformed";
    case DecodeStatus::kTrailingBytes: return "trailing bytes";
  }
  return "unknown";
}

// Decodes the LCM payload data[0, size) as one message of type Msg (a
// generated wbc type) into *msg.
// Accepts the payload only when the generated decoder consumes exactly `size`
// bytes. The generated decoder throws std::length_error / std::bad_alloc on a
// negative or absurd count; those become kMalformed here, never an escape.
// Preconditions: msg != nullptr; data points to `size` readable bytes (data
// may be nullptr when size == 0). When the result is not kOk, *msg holds a
// partly decoded value and must not be used.
// Allocates only when msg's vectors must grow. Throws nothing.
template <class Msg>
DecodeStatus DecodeMessage(const void* data, int size, Msg* msg) noexcept {
  if (size <= 0) return DecodeStatus::kMalformed;
  int used = -1;
  try {
    used = msg->decode(data, 0, size);
  } catch (const std::exception&) {
    return DecodeStatus::kMalformed;
  }
  if (used < 0) return DecodeStatus::kMalformed;
  if (used != size) return DecodeStatus::kTrailingBytes;
  return DecodeStatus::kOk;
}

namespace internal {
template <class Vector>
bool SizeIs(const Vector& v, int32_t count) noexcept {
  return count >= 0 && static_cast<int64_t>(v.size()) == count;
}
}  // namespace internal

// ArraySizeError(msg): nullptr when every variable-length array of msg has
// exactly the length its count field (num_joints, ...) says and every count is
// >= 0; otherwise a static, one-line description of the first mismatch.
// The generated encode() trusts the count fields and reads past a shorter
// vector, so a sender checks this (EncodeMessage does) before encoding.
// Throws nothing, allocates nothing.
inline const char* ArraySizeError(const wbc::wrench_t&) noexcept {
  return nullptr;  // fixed-size arrays only
}

inline const char* ArraySizeError(const wbc::robot_state_t& m) noexcept {
  using internal::SizeIs;
  const int32_t n = m.num_joints;
  if (!SizeIs(m.joint_name, n) || !SizeIs(m.q, n) || !SizeIs(m.qd, n) ||
      !SizeIs(m.tau, n))
    return "robot_state_t: joint_name, q, qd, tau must each have num_joints "
           "(>= 0) entries; resize them or set num_joints";
  if (!SizeIs(m.wrenches, m.num_wrenches))
    return "robot_state_t: wrenches must have num_wrenches (>= 0) entries";
  if (!SizeIs(m.auth_tag, m.auth_tag_size))
    return "robot_state_t: auth_tag must have auth_tag_size (>= 0) entries";
  return nullptr;
}

inline const char* ArraySizeError(const wbc::joint_command_t& m) noexcept {
  using internal::SizeIs;
  const int32_t n = m.num_joints;
  if (!SizeIs(m.joint_name, n) || !SizeIs(m.q_ref, n) || !SizeIs(m.qd_ref, n) ||
      !SizeIs(m.tau_ff, n) || !SizeIs(m.kp, n) || !SizeIs(m.kd, n))
    return "joint_command_t: joint_name, q_ref, qd_ref, tau_ff, kp, kd must "
           "each have num_joints (>= 0) entries; resize them or set num_joints";
  if (!SizeIs(m.auth_tag, m.auth_tag_size))
    return "joint_command_t: auth_tag must have auth_tag_size (>= 0) entries; set "
           "auth_tag_size = 0 without a key";
  return nullptr;
}

inline const char* ArraySizeError(const wbc::task_reference_t& m) noexcept {
  using internal::SizeIs;
  if (!SizeIs(m.joint_name, m.num_joints) || !SizeIs(m.value, m.num_joints))
    return "task_reference_t: joint_name and value must each have num_joints "
           "(>= 0) entries; resize them or set num_joints";
  if (!SizeIs(m.auth_tag, m.auth_tag_size))
    return "task_reference_t: auth_tag must have auth_tag_size (>= 0) entries";
  return nullptr;
}

inline const char* ArraySizeError(const wbc::controller_status_t& m) noexcept {
  using internal::SizeIs;
  const int32_t l = m.num_levels;
  if (!SizeIs(m.level_time_us, l) || !SizeIs(m.level_status, l) ||
      !SizeIs(m.level_iterations, l))
    return "controller_status_t: level_time_us, level_status, "
           "level_iterations must each have num_levels (>= 0) entries";
  const int32_t n = m.num_joints;
  if (!SizeIs(m.joint_name, n) || !SizeIs(m.tau_predicted, n) ||
      !SizeIs(m.tau_limit_min, n) || !SizeIs(m.tau_limit_max, n) ||
      !SizeIs(m.tau_min, n) || !SizeIs(m.tau_max, n) || !SizeIs(m.torque_row, n) ||
      !SizeIs(m.torque_fault, n))
    return "controller_status_t: joint_name, tau_predicted, tau_limit_min, "
           "tau_limit_max, tau_min, tau_max, torque_row, torque_fault must each "
           "have num_joints (>= 0) entries";
  const int32_t c = m.num_constraints;
  if (!SizeIs(m.constraint_name, c) || !SizeIs(m.constraint_enabled, c) ||
      !SizeIs(m.constraint_binding, c))
    return "controller_status_t: constraint_name, constraint_enabled, "
           "constraint_binding must each have num_constraints (>= 0) entries";
  if (!SizeIs(m.task_name, m.num_tasks) || !SizeIs(m.task_error, m.num_tasks))
    return "controller_status_t: task_name and task_error must each have "
           "num_tasks (>= 0) entries";
  const int32_t r = m.num_references;
  if (!SizeIs(m.reference_utime, r) || !SizeIs(m.reference_task, r) ||
      !SizeIs(m.reference_accepted, r) || !SizeIs(m.reference_error, r))
    return "controller_status_t: reference_utime, reference_task, reference_accepted, "
           "reference_error must each have num_references (>= 0) entries";
  if (!SizeIs(m.fault_kind, m.num_fault_kinds) || !SizeIs(m.fault_count, m.num_fault_kinds))
    return "controller_status_t: fault_kind and fault_count must each have num_fault_kinds "
           "(>= 0) entries";
  if (!SizeIs(m.recent_fault, m.num_recent_faults))
    return "controller_status_t: recent_fault must have num_recent_faults (>= 0) entries";
  if (!SizeIs(m.auth_tag, m.auth_tag_size))
    return "controller_status_t: auth_tag must have auth_tag_size (>= 0) entries";
  return nullptr;
}

inline const char* ArraySizeError(const wbc::state_ack_t& m) noexcept {
  return internal::SizeIs(m.auth_tag, m.auth_tag_size)
             ? nullptr
             : "state_ack_t: auth_tag must have auth_tag_size (>= 0) entries";
}
inline const char* ArraySizeError(const wbc::estop_t&) noexcept { return nullptr; }
inline const char* ArraySizeError(const wbc::supervisor_status_t&) noexcept { return nullptr; }
inline const char* ArraySizeError(const wbc::bridge_status_t&) noexcept { return nullptr; }
inline const char* ArraySizeError(const wbc::plan_check_t& m) noexcept {
  return internal::SizeIs(m.binding, m.num_binding) ? nullptr
                                          : "plan_check_t: binding must have num_binding (>= 0) entries";
}

// Encodes msg (a generated wbc type) into *buffer, resized to the encoded
// length: buffer->size() == the returned byte count.
// Returns the encoded size in bytes (> 0), or -1 without touching *buffer when
// ArraySizeError(msg) reports a mismatch (the caller can ask it why).
// Preconditions: buffer != nullptr. Allocates only when buffer must grow;
// throws only what std::vector::resize throws (std::bad_alloc).
template <class Msg>
int EncodeMessage(const Msg& msg, std::vector<uint8_t>* buffer) {
  if (ArraySizeError(msg) != nullptr) return -1;
  const int size = msg.getEncodedSize();
  buffer->resize(static_cast<size_t>(size));
  const int written = msg.encode(buffer->data(), 0, size);
  if (written != size) return -1;  // unreachable when the sizes check out
  return written;
}

}  // namespace lcmtypes
}  // namespace wbc
