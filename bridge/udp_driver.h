#pragma once
// The udp driver: the robot link of bridge/PROTOCOL.md over a UDP socket.
// Each period the robot sends one sensors packet and the bridge one targets
// packet; this is the bridge's end.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "bridge/reject_counts.h"
#include "bridge/robot_driver.h"
#include "bridge/sequence_tracker.h"
#include "bridge/udp_protocol.h"
#include "bridge/udp_socket.h"

namespace wbc::bridge {

class UdpDriver : public RobotDriver {
 public:
  // Binds `local_address` (where the robot sends its sensors, HOST:PORT) and
  // sends the targets to `robot_address`. Throws std::runtime_error for a
  // malformed or unknown address or one that cannot be bound (in use),
  // naming it.
  UdpDriver(RobotLayout layout, const std::string& local_address,
            const std::string& robot_address);

  const RobotLayout& layout() const override { return layout_; }
  // Waits up to `timeout` for a datagram, then takes every one queued: the
  // newest valid sensors packet by seq wins, the others are counted (lost:
  // seq gaps; rejected: refused by the codec, or not newer than the last
  // taken). Returns at the first wait that brought a frame. No allocation.
  bool Read(SensorFrame* frame, std::chrono::nanoseconds timeout) override;
  // Encodes and sends the targets with the next seq (from 1) and the
  // bridge's steady clock (us) as the packet's time. No allocation.
  void Write(const JointTargets& targets) override;
  LinkStats link_stats() const override { return stats_; }

  uint32_t layout_id() const { return layout_id_; }
  // The codec's refusals per reason (frames_rejected is their total plus
  // stale()).
  const RejectCounts& rejects() const { return rejects_; }
  // Valid packets not newer than the last taken (duplicates, reordered).
  int64_t stale() const { return stale_; }
  // Targets the socket refused to send (still counted in targets_sent).
  int64_t send_failures() const { return send_failures_; }

 private:
  // Takes every queued datagram; true if one became the newest frame.
  bool Drain() noexcept;

  RobotLayout layout_;
  uint32_t layout_id_;
  UdpAddress robot_;
  UdpSocket socket_;
  std::vector<uint8_t> receive_buffer_, send_buffer_;
  SensorFrame scratch_, newest_;  // a decoded packet; the newest taken
  SequenceTracker sensors_seq_;
  SequenceTracker echo_seq_;  // the targets packets whose round trip was measured
  uint32_t targets_seq_ = 0;
  RejectCounts rejects_;
  int64_t stale_ = 0, send_failures_ = 0;
  LinkStats stats_;
};

}  // namespace wbc::bridge
