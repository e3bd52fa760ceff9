// The robot link's codec (bridge/udp_protocol.h): the CRC's test vector,
// exact round trips, and each DecodeResult from the corruption that should
// produce it, with the outputs left unchanged.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "bridge/udp_protocol.h"

namespace {

using wbc::bridge::DecodeResult;
using wbc::bridge::JointTargets;
using wbc::bridge::PacketInfo;
using wbc::bridge::RobotLayout;
using wbc::bridge::SensorFrame;

RobotLayout TestLayout() {
  RobotLayout layout;
  layout.joint_names = {"hip", "knee", "ankle"};
  layout.ft_frames = {"l_leg_ft", "r_leg_ft"};
  layout.imu_frame = "imu_link";
  return layout;
}

// Every value distinct, with bits in every byte of the mantissa.
SensorFrame TestFrame(const RobotLayout& layout) {
  SensorFrame frame;
  frame.Resize(layout);
  double x = 0.1234567890123;
  const auto next = [&x] { return x = x * 1.7 - 0.31; };
  for (auto* array : {&frame.q, &frame.qd, &frame.tau, &frame.ft})
    for (double& v : *array) v = next();
  for (double& v : frame.imu_orientation) v = next();
  for (double& v : frame.imu_angular_velocity) v = next();
  for (double& v : frame.imu_linear_acceleration) v = next();
  return frame;
}

JointTargets TestTargets(int n) {
  JointTargets targets;
  targets.Resize(n);
  double x = -2.718281828459;
  for (auto* array : {&targets.q_ref, &targets.qd_ref, &targets.tau_ff, &targets.kp, &targets.kd,
                      &targets.tau_limit})
    for (double& v : *array) v = x = x * -1.3 + 0.77;
  return targets;
}

uint32_t ReadU32(const std::vector<uint8_t>& p, std::size_t at) {
  return p[at] | (p[at + 1] << 8) | (p[at + 2] << 16) | (static_cast<uint32_t>(p[at + 3]) << 24);
}
void WriteU32(std::vector<uint8_t>* p, std::size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) (*p)[at + k] = static_cast<uint8_t>(v >> (8 * k));
}
// Recomputes the trailer after an edit, so that a check after the CRC's sees it.
void Reseal(std::vector<uint8_t>* p) {
  WriteU32(p, p->size() - 4, wbc::bridge::Crc32(p->data(), p->size() - 4));
}

bool SameFrame(const SensorFrame& a, const SensorFrame& b) {
  return a.q == b.q && a.qd == b.qd && a.tau == b.tau && a.ft == b.ft &&
         std::memcmp(a.imu_orientation, b.imu_orientation, sizeof a.imu_orientation) == 0 &&
         std::memcmp(a.imu_angular_velocity, b.imu_angular_velocity,
                     sizeof a.imu_angular_velocity) == 0 &&
         std::memcmp(a.imu_linear_acceleration, b.imu_linear_acceleration,
                     sizeof a.imu_linear_acceleration) == 0;
}

bool SameTargets(const JointTargets& a, const JointTargets& b) {
  return a.q_ref == b.q_ref && a.qd_ref == b.qd_ref && a.tau_ff == b.tau_ff && a.kp == b.kp &&
         a.kd == b.kd && a.tau_limit == b.tau_limit;
}

struct Encoded {
  RobotLayout layout = TestLayout();
  uint32_t id = wbc::bridge::LayoutId(layout);
  SensorFrame frame = TestFrame(layout);
  PacketInfo info{4000000001u, -123456789012345, 77, 987654321012};
  std::vector<uint8_t> sensors;
  JointTargets targets = TestTargets(3);
  std::vector<uint8_t> targets_packet;
  Encoded() {
    wbc::bridge::EncodeSensors(frame, id, info, &sensors);
    PacketInfo t{12, 34};
    wbc::bridge::EncodeTargets(targets, id, t, &targets_packet);
  }
};

// Decodes `packet` as sensors into a frame holding sentinels; checks the
// result and, when it is a refusal, that the outputs kept their sentinels.
DecodeResult DecodeChecked(const Encoded& e, const std::vector<uint8_t>& packet) {
  SensorFrame out;
  out.Resize(e.layout);
  out.q.assign(out.q.size(), -7.0);
  out.seq = 5;
  const SensorFrame before = out;
  PacketInfo info{1, 2, 3, 4};
  const DecodeResult result =
      wbc::bridge::DecodeSensors(packet.data(), packet.size(), e.id, &out, &info);
  if (result != DecodeResult::kOk) {
    CHECK(SameFrame(out, before));
    CHECK(out.seq == 5);
    CHECK(info.seq == 1);
    CHECK(info.echo_time_us == 4);
  }
  return result;
}

}  // namespace

TEST_CASE("Crc32 of \"123456789\" is the standard check value 0xCBF43926", "[bridge][protocol]") {
  const std::string text = "123456789";
  CHECK(wbc::bridge::Crc32(reinterpret_cast<const uint8_t*>(text.data()), text.size()) ==
        0xCBF43926u);
  CHECK(wbc::bridge::Crc32(nullptr, 0) == 0u);
}

TEST_CASE("a sensors packet round-trips exactly, header and echo included", "[bridge][protocol]") {
  const Encoded e;
  CHECK(e.sensors.size() == wbc::bridge::SensorsPacketBytes(3, 2));
  CHECK(e.sensors.size() == 32 + 8 * (3 * 3 + 6 * 2 + 10) + 16 + 4);
  CHECK(ReadU32(e.sensors, 0) == wbc::bridge::kProtocolMagic);
  SensorFrame out;
  out.Resize(e.layout);
  PacketInfo info;
  REQUIRE(wbc::bridge::DecodeSensors(e.sensors.data(), e.sensors.size(), e.id, &out, &info) ==
          DecodeResult::kOk);
  CHECK(SameFrame(out, e.frame));
  CHECK(info.seq == e.info.seq);
  CHECK(info.time_us == e.info.time_us);
  CHECK(info.echo_seq == e.info.echo_seq);
  CHECK(info.echo_time_us == e.info.echo_time_us);
  CHECK(out.seq == e.info.seq);
  CHECK(out.robot_time_us == e.info.time_us);
}

TEST_CASE("a targets packet round-trips exactly", "[bridge][protocol]") {
  const Encoded e;
  CHECK(e.targets_packet.size() == wbc::bridge::TargetsPacketBytes(3));
  CHECK(e.targets_packet.size() == 32 + 8 * 6 * 3 + 4);
  JointTargets out;
  out.Resize(3);
  PacketInfo info;
  REQUIRE(wbc::bridge::DecodeTargets(e.targets_packet.data(), e.targets_packet.size(), e.id, &out,
                                     &info) == DecodeResult::kOk);
  CHECK(SameTargets(out, e.targets));
  CHECK(info.seq == 12);
  CHECK(info.time_us == 34);
}

TEST_CASE("a flipped bit anywhere in a packet gives kBadCrc", "[bridge][protocol]") {
  const Encoded e;
  for (std::size_t at = 0; at < e.sensors.size(); ++at) {
    for (const uint8_t mask : {0x01, 0x80}) {
      auto packet = e.sensors;
      packet[at] ^= mask;
      INFO("byte " << at);
      CHECK(DecodeChecked(e, packet) == DecodeResult::kBadCrc);
    }
  }
  for (std::size_t at = 0; at < e.targets_packet.size(); ++at) {
    auto packet = e.targets_packet;
    packet[at] ^= 0x10;
    JointTargets out = TestTargets(3);
    const JointTargets before = out;
    PacketInfo info;
    CHECK(wbc::bridge::DecodeTargets(packet.data(), packet.size(), e.id, &out, &info) ==
          DecodeResult::kBadCrc);
    CHECK(SameTargets(out, before));
  }
}

TEST_CASE("each header or payload fault, resealed, gives its own DecodeResult",
          "[bridge][protocol]") {
  const Encoded e;
  const auto edited = [&](auto edit) {
    auto packet = e.sensors;
    edit(&packet);
    Reseal(&packet);
    return DecodeChecked(e, packet);
  };
  CHECK(DecodeChecked(e, std::vector<uint8_t>(e.sensors.begin(), e.sensors.begin() + 35)) ==
        DecodeResult::kTooShort);
  CHECK(edited([](auto* p) { (*p)[0] ^= 1; }) == DecodeResult::kBadMagic);
  CHECK(edited([](auto* p) { (*p)[4] = 2; }) == DecodeResult::kBadVersion);
  CHECK(edited([](auto* p) { (*p)[6] = 2; }) == DecodeResult::kBadType);  // a targets type
  CHECK(edited([](auto* p) { (*p)[8] ^= 1; }) == DecodeResult::kBadLayout);
  CHECK(edited([](auto* p) { (*p)[12] = 4; }) == DecodeResult::kBadSize);  // n
  CHECK(edited([](auto* p) { (*p)[14] = 1; }) == DecodeResult::kBadSize);  // m
  CHECK(edited([](auto* p) { p->insert(p->end() - 4, 8, 0); }) == DecodeResult::kBadSize);
  CHECK(edited([](auto* p) { p->erase(p->end() - 12, p->end() - 4); }) == DecodeResult::kBadSize);
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    // The first q and the last IMU value (the array's two ends).
    for (const std::size_t at : {std::size_t{32}, 32 + 8 * std::size_t{3 * 3 + 6 * 2 + 9}}) {
      INFO("value at byte " << at);
      CHECK(edited([&](auto* p) { std::memcpy(p->data() + at, &bad, 8); }) ==
            DecodeResult::kNotFinite);
    }
  }
  // A sensors packet is not a targets packet, even with the right layout.
  JointTargets targets = TestTargets(3);
  PacketInfo info;
  CHECK(wbc::bridge::DecodeTargets(e.sensors.data(), e.sensors.size(), e.id, &targets, &info) ==
        DecodeResult::kBadType);
  CHECK(std::string(wbc::bridge::DecodeResultText(DecodeResult::kBadLayout)) == "bad_layout");
}

TEST_CASE("LayoutId changes when any name changes or moves", "[bridge][protocol]") {
  const RobotLayout layout = TestLayout();
  const uint32_t id = wbc::bridge::LayoutId(layout);
  CHECK(id == wbc::bridge::LayoutId(TestLayout()));
  RobotLayout swapped = layout;
  std::swap(swapped.joint_names[0], swapped.joint_names[1]);
  CHECK(wbc::bridge::LayoutId(swapped) != id);
  RobotLayout moved = layout;  // a joint name becomes the first F/T frame's
  moved.ft_frames.insert(moved.ft_frames.begin(), moved.joint_names.back());
  moved.joint_names.pop_back();
  CHECK(wbc::bridge::LayoutId(moved) != id);
  RobotLayout imu = layout;
  imu.imu_frame = "torso";
  CHECK(wbc::bridge::LayoutId(imu) != id);
}
