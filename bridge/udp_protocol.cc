#include "bridge/udp_protocol.h"

#include <array>
#include <cmath>
#include <cstring>
#include <string>

namespace wbc::bridge {
namespace {

constexpr std::size_t kTrailerBytes = 4;  // the CRC
constexpr std::size_t kEchoBytes = 16;    // u32 echo_seq, u32 0, i64 echo_time_us
constexpr std::size_t kImuValues = 4 + 3 + 3;
constexpr int kTargetArrays = 6;          // q_ref qd_ref tau_ff kp kd tau_limit

// The doubles of a sensors packet: q qd tau, the wrenches, the IMU.
std::size_t SensorValues(int n, int m) {
  return 3 * static_cast<std::size_t>(n) + 6 * static_cast<std::size_t>(m) + kImuValues;
}

// The CRC-32 table of the reflected polynomial 0xEDB88320, built at compile time.
constexpr std::array<uint32_t, 256> MakeCrcTable() {
  std::array<uint32_t, 256> table{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
constexpr std::array<uint32_t, 256> kCrcTable = MakeCrcTable();

// Little-endian writes and reads, whatever the host's byte order.
void PutU16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void PutU32(uint8_t* p, uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
}
void PutU64(uint8_t* p, uint64_t v) {
  for (int k = 0; k < 8; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
}
uint16_t GetU16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint32_t GetU32(const uint8_t* p) {
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<uint32_t>(p[k]) << (8 * k);
  return v;
}
uint64_t GetU64(const uint8_t* p) {
  uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= static_cast<uint64_t>(p[k]) << (8 * k);
  return v;
}
void PutF64(uint8_t* p, double x) {
  uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  PutU64(p, bits);
}
double GetF64(const uint8_t* p) {
  const uint64_t bits = GetU64(p);
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

// Writes `count` doubles at *p and advances it.
void PutArray(uint8_t** p, const double* values, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k, *p += 8) PutF64(*p, values[k]);
}
void GetArray(const uint8_t** p, double* values, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k, *p += 8) values[k] = GetF64(*p);
}

void PutHeader(uint8_t* p, PacketType type, uint32_t layout_id, int n, int m,
               const PacketInfo& info) {
  PutU32(p + 0, kProtocolMagic);
  PutU16(p + 4, kProtocolVersion);
  p[6] = static_cast<uint8_t>(type);
  p[7] = 0;
  PutU32(p + 8, layout_id);
  PutU16(p + 12, static_cast<uint16_t>(n));
  PutU16(p + 14, static_cast<uint16_t>(m));
  PutU32(p + 16, info.seq);
  PutU32(p + 20, 0);
  PutU64(p + 24, static_cast<uint64_t>(info.time_us));
}

void PutCrc(std::vector<uint8_t>* out) {
  const std::size_t body = out->size() - kTrailerBytes;
  PutU32(out->data() + body, Crc32(out->data(), body));
}

// The checks every packet shares, in DecodeResult's order. The packet for
// the expected n and m has expected_size bytes, `values` doubles after the
// header.
DecodeResult CheckPacket(const uint8_t* data, std::size_t size, PacketType type,
                         uint32_t layout_id, int n, int m, std::size_t expected_size,
                         std::size_t values) {
  if (size < kHeaderBytes + kTrailerBytes) return DecodeResult::kTooShort;
  if (Crc32(data, size - kTrailerBytes) != GetU32(data + size - kTrailerBytes))
    return DecodeResult::kBadCrc;
  if (GetU32(data + 0) != kProtocolMagic) return DecodeResult::kBadMagic;
  if (GetU16(data + 4) != kProtocolVersion) return DecodeResult::kBadVersion;
  if (data[6] != static_cast<uint8_t>(type)) return DecodeResult::kBadType;
  if (GetU32(data + 8) != layout_id) return DecodeResult::kBadLayout;
  if (GetU16(data + 12) != n || GetU16(data + 14) != m || size != expected_size)
    return DecodeResult::kBadSize;
  for (std::size_t k = 0; k < values; ++k)
    if (!std::isfinite(GetF64(data + kHeaderBytes + 8 * k))) return DecodeResult::kNotFinite;
  return DecodeResult::kOk;
}

void GetHeaderInfo(const uint8_t* data, PacketInfo* info) {
  info->seq = GetU32(data + 16);
  info->time_us = static_cast<int64_t>(GetU64(data + 24));
}

}  // namespace

uint32_t Crc32(const uint8_t* data, std::size_t size) noexcept {
  uint32_t c = 0xFFFFFFFFu;
  for (std::size_t k = 0; k < size; ++k) c = kCrcTable[(c ^ data[k]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

uint32_t LayoutId(const RobotLayout& layout) {
  std::string text;
  for (const auto& name : layout.joint_names) text += name + '\n';
  text += '\n';
  for (const auto& name : layout.ft_frames) text += name + '\n';
  text += '\n';
  text += layout.imu_frame + '\n';
  return Crc32(reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

std::size_t SensorsPacketBytes(int num_joints, int num_ft) noexcept {
  return kHeaderBytes + 8 * SensorValues(num_joints, num_ft) + kEchoBytes + kTrailerBytes;
}

std::size_t TargetsPacketBytes(int num_joints) noexcept {
  return kHeaderBytes + 8 * kTargetArrays * static_cast<std::size_t>(num_joints) + kTrailerBytes;
}

const char* DecodeResultText(DecodeResult result) noexcept {
  switch (result) {
    case DecodeResult::kOk: return "ok";
    case DecodeResult::kTooShort: return "too_short";
    case DecodeResult::kBadCrc: return "bad_crc";
    case DecodeResult::kBadMagic: return "bad_magic";
    case DecodeResult::kBadVersion: return "bad_version";
    case DecodeResult::kBadType: return "bad_type";
    case DecodeResult::kBadLayout: return "bad_layout";
    case DecodeResult::kBadSize: return "bad_size";
    case DecodeResult::kNotFinite: return "not_finite";
  }
  return "unknown";
}

void EncodeSensors(const SensorFrame& frame, uint32_t layout_id, const PacketInfo& info,
                   std::vector<uint8_t>* out) {
  const int n = static_cast<int>(frame.q.size());
  const int m = static_cast<int>(frame.ft.size() / 6);
  out->resize(SensorsPacketBytes(n, m));
  uint8_t* p = out->data();
  PutHeader(p, PacketType::kSensors, layout_id, n, m, info);
  p += kHeaderBytes;
  PutArray(&p, frame.q.data(), n);
  PutArray(&p, frame.qd.data(), n);
  PutArray(&p, frame.tau.data(), n);
  PutArray(&p, frame.ft.data(), 6 * static_cast<std::size_t>(m));
  PutArray(&p, frame.imu_orientation, 4);
  PutArray(&p, frame.imu_angular_velocity, 3);
  PutArray(&p, frame.imu_linear_acceleration, 3);
  PutU32(p, info.echo_seq);
  PutU32(p + 4, 0);
  PutU64(p + 8, static_cast<uint64_t>(info.echo_time_us));
  PutCrc(out);
}

void EncodeTargets(const JointTargets& targets, uint32_t layout_id, const PacketInfo& info,
                   std::vector<uint8_t>* out) {
  const int n = static_cast<int>(targets.q_ref.size());
  out->resize(TargetsPacketBytes(n));
  uint8_t* p = out->data();
  PutHeader(p, PacketType::kTargets, layout_id, n, 0, info);
  p += kHeaderBytes;
  for (const auto* array : {&targets.q_ref, &targets.qd_ref, &targets.tau_ff, &targets.kp,
                            &targets.kd, &targets.tau_limit})
    PutArray(&p, array->data(), n);
  PutCrc(out);
}

DecodeResult DecodeSensors(const uint8_t* data, std::size_t size, uint32_t layout_id,
                           SensorFrame* frame, PacketInfo* info) noexcept {
  const int n = static_cast<int>(frame->q.size());
  const int m = static_cast<int>(frame->ft.size() / 6);
  const DecodeResult result = CheckPacket(data, size, PacketType::kSensors, layout_id, n, m,
                                          SensorsPacketBytes(n, m), SensorValues(n, m));
  if (result != DecodeResult::kOk) return result;
  GetHeaderInfo(data, info);
  frame->seq = info->seq;
  frame->robot_time_us = info->time_us;
  const uint8_t* p = data + kHeaderBytes;
  GetArray(&p, frame->q.data(), n);
  GetArray(&p, frame->qd.data(), n);
  GetArray(&p, frame->tau.data(), n);
  GetArray(&p, frame->ft.data(), 6 * static_cast<std::size_t>(m));
  GetArray(&p, frame->imu_orientation, 4);
  GetArray(&p, frame->imu_angular_velocity, 3);
  GetArray(&p, frame->imu_linear_acceleration, 3);
  info->echo_seq = GetU32(p);
  info->echo_time_us = static_cast<int64_t>(GetU64(p + 8));
  return DecodeResult::kOk;
}

DecodeResult DecodeTargets(const uint8_t* data, std::size_t size, uint32_t layout_id,
                           JointTargets* targets, PacketInfo* info) noexcept {
  const int n = static_cast<int>(targets->q_ref.size());
  const DecodeResult result =
      CheckPacket(data, size, PacketType::kTargets, layout_id, n, 0, TargetsPacketBytes(n),
                  kTargetArrays * static_cast<std::size_t>(n));
  if (result != DecodeResult::kOk) return result;
  GetHeaderInfo(data, info);
  info->echo_seq = 0;
  info->echo_time_us = 0;
  const uint8_t* p = data + kHeaderBytes;
  for (auto* array : {&targets->q_ref, &targets->qd_ref, &targets->tau_ff, &targets->kp,
                      &targets->kd, &targets->tau_limit})
    GetArray(&p, array->data(), n);
  return DecodeResult::kOk;
}

}  // namespace wbc::bridge
