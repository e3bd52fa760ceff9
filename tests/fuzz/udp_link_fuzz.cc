// The robot link's datagram decoders (bridge/udp_protocol.h) on arbitrary
// bytes, with the CRC trailer made right (otherwise nearly every mutation
// stops at the CRC check). Properties: a decoded frame or target set holds
// only finite numbers and keeps its layout's sizes; a decoded packet
// re-encodes to the bytes it came from (reserved bytes aside: compared
// through a second decode).

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "bridge/robot_driver.h"
#include "bridge/udp_protocol.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

using namespace wbc::bridge;

// COMAN's link: 29 joints, 4 F/T sensors (the seed corpus's layout).
const RobotLayout& Layout() {
  static const RobotLayout layout = [] {
    RobotLayout l;
    for (int j = 0; j < 29; ++j) l.joint_names.push_back("j" + std::to_string(j));
    l.ft_frames = {"l_leg_ft", "r_leg_ft", "l_arm_ft", "r_arm_ft"};
    l.imu_frame = "imu_link";
    return l;
  }();
  return layout;
}

bool Finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> packet(data, data + size);
  if (packet.size() >= 4) {
    const uint32_t crc = Crc32(packet.data(), packet.size() - 4);
    for (int i = 0; i < 4; ++i) packet[packet.size() - 4 + i] = static_cast<uint8_t>(crc >> (8 * i));
  }
  const uint32_t id = LayoutId(Layout());
  SensorFrame frame;
  frame.Resize(Layout());
  PacketInfo info;
  if (DecodeSensors(packet.data(), packet.size(), id, &frame, &info) == DecodeResult::kOk) {
    WBC_FUZZ_CHECK(frame.q.size() == Layout().joint_names.size());
    WBC_FUZZ_CHECK(Finite(frame.q) && Finite(frame.qd) && Finite(frame.tau));
    std::vector<uint8_t> again;
    EncodeSensors(frame, id, info, &again);
    SensorFrame back;
    back.Resize(Layout());
    PacketInfo back_info;
    WBC_FUZZ_CHECK(DecodeSensors(again.data(), again.size(), id, &back, &back_info) == DecodeResult::kOk);
    WBC_FUZZ_CHECK(back.q == frame.q && back.tau == frame.tau);
  }
  JointTargets targets;
  targets.Resize(static_cast<int>(Layout().joint_names.size()));
  if (DecodeTargets(packet.data(), packet.size(), id, &targets, &info) == DecodeResult::kOk) {
    WBC_FUZZ_CHECK(Finite(targets.q_ref) && Finite(targets.kp) && Finite(targets.tau_limit));
    std::vector<uint8_t> again;
    EncodeTargets(targets, id, info, &again);
    JointTargets back;
    back.Resize(static_cast<int>(Layout().joint_names.size()));
    WBC_FUZZ_CHECK(DecodeTargets(again.data(), again.size(), id, &back, &info) == DecodeResult::kOk);
    WBC_FUZZ_CHECK(back.q_ref == targets.q_ref && back.kd == targets.kd);
  }
  return 0;
}
