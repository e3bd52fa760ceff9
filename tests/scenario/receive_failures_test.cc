// ReceiveFailures: one failed LCM receive aborts no run; only a run of them
// without a successful receive between does.

#include "scenario/receive_failures.h"

#include <catch2/catch.hpp>

namespace wbc::scenario {
namespace {

TEST_CASE("ReceiveFailures: transient failures are retried, a broken socket aborts") {
  ReceiveFailures f;
  for (int i = 0; i < 10; ++i) {
    CHECK_FALSE(f.Failed(-1));
    CHECK_FALSE(f.Failed(1));  // a message in between: the count starts again
  }
  CHECK(f.in_a_row() == 0);
  CHECK(f.total() == 10);
  for (int i = 1; i < ReceiveFailures::kMaxInARow; ++i) CHECK_FALSE(f.Failed(-1));
  CHECK(f.Failed(-1));
  CHECK_FALSE(ReceiveFailures().Failed(0));  // a timeout is no failure
}

}  // namespace
}  // namespace wbc::scenario
