#include "bridge/udp_driver.h"

#include <algorithm>
#include <utility>

namespace wbc::bridge {
namespace {

using Clock = std::chrono::steady_clock;

int64_t SteadyMicroseconds() {
  return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch())
      .count();
}

}  // namespace

UdpDriver::UdpDriver(RobotLayout layout, const std::string& local_address,
                     const std::string& robot_address)
    : layout_(std::move(layout)),
      layout_id_(LayoutId(layout_)),
      robot_(ParseUdpAddress(robot_address)),
      socket_(ParseUdpAddress(local_address)) {
  const int n = static_cast<int>(layout_.joint_names.size());
  const int m = static_cast<int>(layout_.ft_frames.size());
  // One byte more than a packet: a longer datagram shows as cut (kBadSize).
  receive_buffer_.resize(SensorsPacketBytes(n, m) + 1);
  send_buffer_.resize(TargetsPacketBytes(n));
  scratch_.Resize(layout_);
  newest_.Resize(layout_);
}

bool UdpDriver::Drain() noexcept {
  bool fresh = false;
  long size;
  while ((size = socket_.Receive(receive_buffer_.data(), receive_buffer_.size())) >= 0) {
    const auto length = std::min<std::size_t>(static_cast<std::size_t>(size), receive_buffer_.size());
    PacketInfo info;
    const DecodeResult result =
        DecodeSensors(receive_buffer_.data(), length, layout_id_, &scratch_, &info);
    if (result != DecodeResult::kOk) {
      rejects_.Add(result);
      ++stats_.frames_rejected;
      continue;
    }
    const int64_t skipped = sensors_seq_.Take(info.seq);
    if (skipped < 0) {
      ++stale_;
      ++stats_.frames_rejected;
      continue;
    }
    stats_.frames_lost += skipped;
    ++stats_.frames_received;
    scratch_.seq = sensors_seq_.last();
    std::swap(scratch_, newest_);
    fresh = true;
    // The round trip of a targets packet the robot names for the first time.
    if (info.echo_seq != 0 && echo_seq_.Take(info.echo_seq) >= 0) {
      stats_.latency_ms = static_cast<double>(SteadyMicroseconds() - info.echo_time_us) * 1e-3;
      stats_.max_latency_ms = std::max(stats_.max_latency_ms, stats_.latency_ms);
    }
  }
  return fresh;
}

bool UdpDriver::Read(SensorFrame* frame, std::chrono::nanoseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  bool fresh = Drain();
  while (!fresh) {
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero() || !socket_.WaitReadable(left)) break;
    fresh = Drain();
  }
  if (!fresh) return false;
  // Same sizes: the copy reuses *frame's storage.
  *frame = newest_;
  return true;
}

void UdpDriver::Write(const JointTargets& targets) {
  PacketInfo info;
  info.seq = ++targets_seq_;
  info.time_us = SteadyMicroseconds();
  EncodeTargets(targets, layout_id_, info, &send_buffer_);
  if (!socket_.SendTo(robot_, send_buffer_.data(), send_buffer_.size())) ++send_failures_;
  ++stats_.targets_sent;
}

}  // namespace wbc::bridge
