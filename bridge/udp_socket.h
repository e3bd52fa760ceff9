#pragma once
// A non-blocking IPv4 UDP datagram socket, bound to a local HOST:PORT, for
// both ends of the robot link (bridge/udp_protocol.h). Set-up allocates and
// throws; sending, waiting and receiving do neither.

#include <netinet/in.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace wbc::bridge {

// An IPv4 address and port, and how it was written.
struct UdpAddress {
  sockaddr_in address{};
  std::string text;  // "HOST:PORT" as given
};

// Parses "HOST:PORT": HOST an IPv4 address or a name that resolves to one
// (localhost), PORT in [1, 65535]. Throws std::runtime_error saying what is
// wrong and what is expected, naming `text`.
UdpAddress ParseUdpAddress(const std::string& text);

class UdpSocket {
 public:
  // Opens a socket bound to `local`. Throws std::runtime_error naming the
  // address and the system's reason (e.g. "Address already in use").
  explicit UdpSocket(const UdpAddress& local);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Sends one datagram to `peer`; false if the system refused it at once
  // (a full send buffer, no route). UDP: arriving is not guaranteed.
  bool SendTo(const UdpAddress& peer, const uint8_t* data, std::size_t size) noexcept;

  // Waits at most `timeout` (0: only looks) until a datagram is queued.
  // False on timeout or when a signal interrupts the wait.
  bool WaitReadable(std::chrono::nanoseconds timeout) noexcept;

  // Takes one queued datagram without waiting: copies at most `capacity`
  // bytes to `data` and returns the datagram's full length (larger than
  // capacity when it was cut), or -1 when none is queued.
  long Receive(uint8_t* data, std::size_t capacity) noexcept;

  const UdpAddress& local() const { return local_; }

 private:
  int fd_ = -1;
  UdpAddress local_;
};

}  // namespace wbc::bridge
