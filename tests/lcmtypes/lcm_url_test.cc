// WithReceiveBuffer: a bigger socket buffer for UDP multicast URLs only.

#include "lcmtypes/lcm_url.h"

#include <catch2/catch.hpp>

namespace wbc::lcmtypes {
namespace {

TEST_CASE("udpm URLs get a receive buffer, others are left alone", "[lcmtypes]") {
  CHECK(WithReceiveBuffer("udpm://239.255.76.67:7667?ttl=0", 1000) ==
        "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=1000");
  CHECK(WithReceiveBuffer("udpm://239.255.76.67:7667", 1000) ==
        "udpm://239.255.76.67:7667?recv_buf_size=1000");
  CHECK(WithReceiveBuffer("udpm://239.255.76.67:7667?recv_buf_size=5", 1000) ==
        "udpm://239.255.76.67:7667?recv_buf_size=5");
  CHECK(WithReceiveBuffer("memq://", 1000) == "memq://");
  CHECK(WithReceiveBuffer("file:///tmp/x.lcmlog?mode=r", 1000) == "file:///tmp/x.lcmlog?mode=r");
}

}  // namespace
}  // namespace wbc::lcmtypes
