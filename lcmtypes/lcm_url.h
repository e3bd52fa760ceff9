#pragma once
// LCM provider URLs as the project's processes open them.

#include <string>

namespace wbc::lcmtypes {

// For a UDP multicast URL (udpm://) without a recv_buf_size option, the URL
// with recv_buf_size=bytes added; any other URL unchanged. The kernel's
// default socket buffer (about 200 kB) holds only tens of milliseconds of
// 1 kHz state, command and status traffic: a process preempted for longer
// loses messages. The kernel caps the size at net.core.rmem_max.
inline std::string WithReceiveBuffer(const std::string& url, int bytes = 4 << 20) {
  if (url.rfind("udpm://", 0) != 0 || url.find("recv_buf_size=") != std::string::npos) return url;
  const char separator = url.find('?') == std::string::npos ? '?' : '&';
  return url + separator + "recv_buf_size=" + std::to_string(bytes);
}

}  // namespace wbc::lcmtypes
