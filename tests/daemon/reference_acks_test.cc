// ReferenceAcks, the references acknowledged in wbcd's statuses: each listed
// once, in order, with its utime, task and reason; at most MAX_REFERENCES
// per status, the rest counted; running totals; arrays matching their count
// (the status encodes); no allocation once warm.

#include "daemon/reference_acks.h"

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "lcmtypes/lcm_codec.h"
#include "tests/support/malloc_counter.h"

namespace wbc::daemon {
namespace {

using S = wbc::controller_status_t;

TEST_CASE("each reference is acknowledged once, in order, with its reason", "[daemon]") {
  ReferenceAcks acks;
  S status{};
  acks.MoveInto(status);
  CHECK(status.num_references == 0);
  CHECK(status.reference_utime.empty());
  CHECK(status.references_accepted == 0);
  CHECK(status.references_refused == 0);
  CHECK(status.references_unreported == 0);

  acks.Record(1001, "left_wrist", "");
  acks.Record(1002, "no_such_task", "no task or constraint named 'no_such_task'");
  acks.Record(0, "", "malformed WBC_REFERENCE (malformed)");
  acks.MoveInto(status);
  REQUIRE(status.num_references == 3);
  CHECK(status.reference_utime == std::vector<int64_t>{1001, 1002, 0});
  CHECK(status.reference_task == std::vector<std::string>{"left_wrist", "no_such_task", ""});
  CHECK(status.reference_accepted == std::vector<int8_t>{1, 0, 0});
  CHECK(status.reference_error ==
        std::vector<std::string>{"", "no task or constraint named 'no_such_task'",
                                 "malformed WBC_REFERENCE (malformed)"});
  CHECK(status.references_accepted == 1);
  CHECK(status.references_refused == 2);
  CHECK(status.references_unreported == 0);
  CHECK(wbc::lcmtypes::ArraySizeError(status) == nullptr);

  // The next status lists none of them again; the totals stay.
  acks.MoveInto(status);
  CHECK(status.num_references == 0);
  CHECK(status.reference_task.empty());
  CHECK(status.reference_error.empty());
  CHECK(status.references_accepted == 1);
  CHECK(status.references_refused == 2);
  CHECK(acks.accepted() == 1);
  CHECK(acks.refused() == 2);
}

TEST_CASE("more than MAX_REFERENCES between two statuses are counted, not listed", "[daemon]") {
  ReferenceAcks acks;
  S status{};
  const int n = S::MAX_REFERENCES + 5;
  for (int i = 0; i < n; ++i) acks.Record(i + 1, "postural", i % 2 ? "refused" : "");
  acks.MoveInto(status);
  REQUIRE(status.num_references == S::MAX_REFERENCES);
  CHECK(status.reference_utime.front() == 1);  // the first ones, in order
  CHECK(status.reference_utime.back() == S::MAX_REFERENCES);
  CHECK(status.references_unreported == 5);
  CHECK(status.references_accepted + status.references_refused == n);  // all counted
  CHECK(status.references_accepted == (n + 1) / 2);
  CHECK(wbc::lcmtypes::ArraySizeError(status) == nullptr);
  acks.MoveInto(status);
  CHECK(status.references_unreported == 0);
}

TEST_CASE("a status reset by the controller (sized afresh) takes the acknowledgements",
          "[daemon]") {
  ReferenceAcks acks;
  S status{};
  acks.Record(7, "com_xy", "");
  acks.MoveInto(status);
  status = S{};  // Controller::Tick sizes a new status: empty arrays, no capacity
  acks.Record(8, "com_xy", "");
  acks.MoveInto(status);
  REQUIRE(status.num_references == 1);
  CHECK(status.reference_utime[0] == 8);
  CHECK(wbc::lcmtypes::ArraySizeError(status) == nullptr);
}

TEST_CASE("once warm, recording short names and handing them over allocates nothing",
          "[daemon]") {
  ReferenceAcks acks;
  S status{};
  // Warm: both sides' arrays get their capacity.
  for (int round = 0; round < 2; ++round) {
    acks.Record(1, "left_wrist", "");
    acks.MoveInto(status);
  }
  const std::string task = "left_wrist";  // within the small-string buffer
  const std::string none;
  const long allocations = test::CountAllocations([&] {
    for (int round = 0; round < 100; ++round) {
      for (int i = 0; i < S::MAX_REFERENCES + 2; ++i) acks.Record(i, task, none);
      acks.MoveInto(status);
      acks.MoveInto(status);  // a status with none
    }
  });
  CHECK(allocations == 0);
}

}  // namespace
}  // namespace wbc::daemon
