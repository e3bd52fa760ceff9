#pragma once
// wbc's robot link protocol, version 1: one UDP datagram per period each
// way between the bridge (the udp driver) and the robot's low-level side
// (wbc-robot-emulator, or a real robot's firmware). bridge/PROTOCOL.md is
// the specification; this is its codec. Pure: no sockets, no allocation
// once the output buffer is sized.
//
// Every datagram, little-endian:
//   header (32 bytes)
//      0  u32  magic 0x55434257 ("WBCU")
//      4  u16  protocol version (kProtocolVersion)
//      6  u8   packet type (PacketType)
//      7  u8   0
//      8  u32  layout id (LayoutId: both sides hold the same joint order)
//     12  u16  number of joints n
//     14  u16  number of F/T sensors m (0 in a targets packet)
//     16  u32  sequence number, +1 per packet of this type and sender
//     20  u32  0
//     24  i64  sender's clock when sent, us
//   payload: IEEE-754 float64 arrays (below)
//   trailer: u32 CRC-32 (IEEE 802.3, zlib's crc32) of all bytes before it
//
// Sensors (robot -> bridge), payload:
//   q[n] qd[n] tau[n] ft[m][6] imu_orientation[4] imu_angular_velocity[3]
//   imu_linear_acceleration[3], then u32 echo_seq, u32 0, i64 echo_time_us:
//   the sequence number and sender clock of the last targets packet the
//   robot applied (0, 0 before the first), for the bridge's round trip.
// Targets (bridge -> robot), payload:
//   q_ref[n] qd_ref[n] tau_ff[n] kp[n] kd[n] tau_limit[n]

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bridge/robot_driver.h"

namespace wbc::bridge {

inline constexpr uint32_t kProtocolMagic = 0x55434257u;
inline constexpr uint16_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderBytes = 32;

enum class PacketType : uint8_t { kSensors = 1, kTargets = 2 };

// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320, zlib's crc32).
uint32_t Crc32(const uint8_t* data, std::size_t size) noexcept;

// CRC-32 of the joint names, then the F/T frames, then the IMU frame, each
// followed by '\n', with a '\n' between the lists: two sides agree on it
// only when they agree on every name and its place.
uint32_t LayoutId(const RobotLayout& layout);

std::size_t SensorsPacketBytes(int num_joints, int num_ft) noexcept;
std::size_t TargetsPacketBytes(int num_joints) noexcept;

// What a packet says besides its arrays.
struct PacketInfo {
  uint32_t seq = 0;
  int64_t time_us = 0;       // the sender's clock when sent
  uint32_t echo_seq = 0;     // sensors only
  int64_t echo_time_us = 0;  // sensors only
};

enum class DecodeResult {
  kOk,
  kTooShort,     // fewer bytes than a header and a trailer
  kBadCrc,       // checked first: any corruption ends here
  kBadMagic,
  kBadVersion,
  kBadType,
  kBadLayout,    // the other side has another joint order or sensor set
  kBadSize,      // n or m differ from the layout, or the length from theirs
  kNotFinite,    // a NaN or an infinity in an array
};
// A short name for logs and summaries: "ok", "too_short", "bad_crc", ...
const char* DecodeResultText(DecodeResult result) noexcept;
inline constexpr int kNumDecodeResults = static_cast<int>(DecodeResult::kNotFinite) + 1;

// Encodes into *out, resized to the packet's size (allocates only when it
// grows). frame/targets are sized for the layout of layout_id. The header's
// seq and time come from `info` (and, for sensors, the echo); a frame's own
// seq and robot_time_us are not read (the robot puts its sample time and
// frame counter in info).
void EncodeSensors(const SensorFrame& frame, uint32_t layout_id, const PacketInfo& info,
                   std::vector<uint8_t>* out);
void EncodeTargets(const JointTargets& targets, uint32_t layout_id, const PacketInfo& info,
                   std::vector<uint8_t>* out);

// Decodes a datagram of `size` bytes into *frame / *targets (already sized
// for the expected layout: their sizes give n and m) and *info; a sensors
// packet's header time and seq also go to frame->robot_time_us and
// frame->seq (the 32-bit seq as it is: a receiver that needs it to grow
// past 2^32 extends it, SequenceTracker). The checks run in the order of
// DecodeResult, so a datagram gets the first reason that applies. On any
// result but kOk the outputs are unchanged. Reserved (0) bytes are not
// checked. No allocation.
DecodeResult DecodeSensors(const uint8_t* data, std::size_t size, uint32_t layout_id,
                           SensorFrame* frame, PacketInfo* info) noexcept;
DecodeResult DecodeTargets(const uint8_t* data, std::size_t size, uint32_t layout_id,
                           JointTargets* targets, PacketInfo* info) noexcept;

}  // namespace wbc::bridge
