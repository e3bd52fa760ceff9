#include "bridge/emulator/robot_link.h"

#include <algorithm>
#include <utility>

namespace wbc::bridge::emulator {
namespace {

// Datagrams a link holds at once: 64 periods' worth, far above any latency
// the options make sense with; beyond it a datagram is dropped.
constexpr std::size_t kLinkCapacity = 64;

}  // namespace

RobotLink::RobotLink(const RobotLayout& layout, const UdpAddress& listen,
                     const UdpAddress& bridge, const LinkImpairment& impairment, uint64_t seed)
    : socket_(listen),
      bridge_(bridge),
      layout_id_(LayoutId(layout)),
      start_(Clock::now()),
      // Each direction its own draws: inbound from seed, outbound from seed + 1.
      inbound_(impairment, seed, kLinkCapacity,
               TargetsPacketBytes(static_cast<int>(layout.joint_names.size())) + 1),
      outbound_(impairment, seed + 1, kLinkCapacity,
                SensorsPacketBytes(static_cast<int>(layout.joint_names.size()),
                                   static_cast<int>(layout.ft_frames.size()))) {
  const int n = static_cast<int>(layout.joint_names.size());
  // One byte more than a packet: a longer datagram shows as cut (kBadSize).
  receive_buffer_.resize(TargetsPacketBytes(n) + 1);
  send_buffer_.resize(SensorsPacketBytes(n, static_cast<int>(layout.ft_frames.size())));
  scratch_.Resize(n);
  newest_.Resize(n);
}

int64_t RobotLink::NowUs() const noexcept {
  return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start_).count();
}

void RobotLink::Receive() noexcept {
  long size;
  while ((size = socket_.Receive(receive_buffer_.data(), receive_buffer_.size())) >= 0) {
    const auto length = std::min<std::size_t>(static_cast<std::size_t>(size), receive_buffer_.size());
    inbound_.Push(NowUs(), receive_buffer_.data(), length);
  }
}

void RobotLink::Release() noexcept {
  const int64_t now_us = NowUs();
  std::size_t size = 0;
  while (const uint8_t* data = outbound_.Pop(now_us, &size)) {
    socket_.SendTo(bridge_, data, size);
    ++sensors_sent_;
  }
  while (const uint8_t* data = inbound_.Pop(now_us, &size)) {
    PacketInfo info;
    const DecodeResult result = DecodeTargets(data, size, layout_id_, &scratch_, &info);
    if (result != DecodeResult::kOk) {
      if (rejects_.Add(result)) new_rejects_ |= 1u << static_cast<int>(result);
      continue;
    }
    if (targets_seq_.Take(info.seq) < 0) {
      ++stale_;
      continue;
    }
    if (fresh_) ++superseded_;
    std::swap(scratch_, newest_);
    newest_info_ = info;
    fresh_ = true;
  }
}

void RobotLink::ServeUntil(Clock::time_point deadline) noexcept {
  for (;;) {
    Receive();
    Release();
    const auto now = Clock::now();
    if (now >= deadline) return;
    // Wake for the next datagram, the next release or the deadline.
    const int64_t next_us = std::min(inbound_.next_release_us(), outbound_.next_release_us());
    auto wake = deadline;
    if (next_us != LLONG_MAX) wake = std::min(wake, start_ + std::chrono::microseconds(next_us));
    if (!socket_.WaitReadable(wake - now) && Clock::now() < wake) return;  // a signal
  }
}

bool RobotLink::TakeTargets(JointTargets* targets, PacketInfo* info) noexcept {
  if (!fresh_) return false;
  fresh_ = false;
  // Same sizes: the copies reuse *targets' storage.
  *targets = newest_;
  *info = newest_info_;
  return true;
}

void RobotLink::SendSensors(const SensorFrame& frame, const PacketInfo& info) noexcept {
  EncodeSensors(frame, layout_id_, info, &send_buffer_);
  outbound_.Push(NowUs(), send_buffer_.data(), send_buffer_.size());
  Release();  // with no latency it leaves now
}

uint32_t RobotLink::TakeNewRejects() noexcept { return std::exchange(new_rejects_, 0u); }

}  // namespace wbc::bridge::emulator
