#include "bridge/udp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace wbc::bridge {

UdpAddress ParseUdpAddress(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    return std::runtime_error("bad UDP address '" + text + "': " + why +
                              " (expected HOST:PORT, e.g. 127.0.0.1:7800)");
  };
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) throw fail("no HOST:PORT");
  const std::string host = text.substr(0, colon), port_text = text.substr(colon + 1);
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 1 || port > 65535)
    throw fail("the port must be a number in [1, 65535]");
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) throw fail("unknown IPv4 host '" + host + "': " + gai_strerror(rc));
  UdpAddress out;
  std::memcpy(&out.address, found->ai_addr, sizeof out.address);
  freeaddrinfo(found);
  out.address.sin_port = htons(static_cast<uint16_t>(port));
  out.text = text;
  return out;
}

UdpSocket::UdpSocket(const UdpAddress& local) : local_(local) {
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0)
    throw std::runtime_error("cannot open a UDP socket: " + std::string(std::strerror(errno)));
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&local.address), sizeof local.address) != 0) {
    const int error = errno;
    close(fd_);
    throw std::runtime_error("cannot bind UDP " + local.text + ": " + std::strerror(error));
  }
}

UdpSocket::~UdpSocket() { close(fd_); }

bool UdpSocket::SendTo(const UdpAddress& peer, const uint8_t* data, std::size_t size) noexcept {
  return sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&peer.address),
                sizeof peer.address) == static_cast<ssize_t>(size);
}

bool UdpSocket::WaitReadable(std::chrono::nanoseconds timeout) noexcept {
  const int64_t ns = std::max<int64_t>(0, timeout.count());
  const timespec wait{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
  pollfd fd{fd_, POLLIN, 0};
  return ppoll(&fd, 1, &wait, nullptr) > 0 && (fd.revents & POLLIN);
}

long UdpSocket::Receive(uint8_t* data, std::size_t capacity) noexcept {
  // MSG_TRUNC: the datagram's real length, so a cut one is seen as too long.
  const ssize_t size = recv(fd_, data, capacity, MSG_DONTWAIT | MSG_TRUNC);
  return size < 0 ? -1 : static_cast<long>(size);
}

}  // namespace wbc::bridge
