#pragma once
// The emulated robot's end of the UDP link: its socket and, in each
// direction, an ImpairedLink (loss, latency, jitter). Received targets wait
// in the inbound link until their delay has passed, then are decoded; the
// newest valid one by seq is kept for the next period. Sensors wait in the
// outbound link, then are sent to the bridge. Memory is fixed at set-up.

#include <chrono>
#include <cstdint>
#include <vector>

#include "bridge/emulator/impaired_link.h"
#include "bridge/reject_counts.h"
#include "bridge/robot_driver.h"
#include "bridge/sequence_tracker.h"
#include "bridge/udp_protocol.h"
#include "bridge/udp_socket.h"

namespace wbc::bridge::emulator {

class RobotLink {
 public:
  using Clock = std::chrono::steady_clock;

  // Binds `listen`, sends to `bridge`. Throws std::runtime_error when the
  // address cannot be bound.
  RobotLink(const RobotLayout& layout, const UdpAddress& listen, const UdpAddress& bridge,
            const LinkImpairment& impairment, uint64_t seed);

  // Until `deadline` (or a signal): receives the bridge's datagrams into the
  // inbound link, decodes those released, sends the sensors released. No
  // allocation.
  void ServeUntil(Clock::time_point deadline) noexcept;
  // The newest valid targets released since the last call, into *targets
  // and *info; false when none came. No allocation.
  bool TakeTargets(JointTargets* targets, PacketInfo* info) noexcept;
  // Queues one sensors packet (it leaves after its delay, or is lost).
  void SendSensors(const SensorFrame& frame, const PacketInfo& info) noexcept;

  // The reasons first seen since the last call, bit r for DecodeResult r
  // (for the once-per-reason message).
  uint32_t TakeNewRejects() noexcept;

  const RejectCounts& rejects() const { return rejects_; }
  int64_t stale_targets() const { return stale_; }         // not newer than the last
  int64_t superseded_targets() const { return superseded_; }  // a newer one came first
  int64_t sensors_sent() const { return sensors_sent_; }
  int64_t sensors_dropped() const { return outbound_.lost() + outbound_.overflowed(); }
  int64_t targets_dropped() const { return inbound_.lost() + inbound_.overflowed(); }

 private:
  int64_t NowUs() const noexcept;
  void Receive() noexcept;  // every queued datagram into the inbound link
  void Release() noexcept;  // what is due from both links

  UdpSocket socket_;
  UdpAddress bridge_;
  uint32_t layout_id_;
  Clock::time_point start_;
  ImpairedLink inbound_, outbound_;
  std::vector<uint8_t> receive_buffer_, send_buffer_;
  JointTargets scratch_, newest_;
  PacketInfo newest_info_;
  bool fresh_ = false;
  SequenceTracker targets_seq_;
  RejectCounts rejects_;
  uint32_t new_rejects_ = 0;
  int64_t stale_ = 0, superseded_ = 0, sensors_sent_ = 0;
};

}  // namespace wbc::bridge::emulator
