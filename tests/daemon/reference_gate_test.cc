// wbcd --plan-gate's references waiting for the planner: batches, one
// checked at a time, answers matched by id, superseded and dropped ones.

#include <catch2/catch.hpp>

#include "daemon/reference_gate.h"

namespace {

wbc::task_reference_t Reference(const std::string& task, int64_t utime) {
  wbc::task_reference_t r{};
  r.task = task;
  r.utime = utime;
  return r;
}

}  // namespace

TEST_CASE("References held together are checked as one batch, one batch at a time") {
  wbc::daemon::ReferenceGate gate;
  CHECK(gate.StartCheck() == nullptr);  // nothing held
  CHECK_FALSE(gate.Hold(Reference("left", 1)).has_value());
  CHECK_FALSE(gate.Hold(Reference("right", 2)).has_value());
  const auto* batch = gate.StartCheck();
  REQUIRE(batch != nullptr);
  REQUIRE(batch->size() == 2);
  CHECK((*batch)[0].task == "left");
  CHECK(gate.checking());
  CHECK(gate.checking_id() == 2);  // its last reference's utime
  // Held while the batch is checked: the next batch, not this one.
  gate.Hold(Reference("waist", 3));
  CHECK(gate.StartCheck() == nullptr);
  // An answer to another id (a batch dropped since) frees nothing.
  CHECK(gate.Answered(1).empty());
  CHECK(gate.checking());
  const auto answered = gate.Answered(2);
  REQUIRE(answered.size() == 2);
  CHECK(answered[1].task == "right");
  CHECK_FALSE(gate.checking());
  const auto* next = gate.StartCheck();
  REQUIRE(next != nullptr);
  REQUIRE(next->size() == 1);
  CHECK(gate.checking_id() == 3);
}

TEST_CASE("A newer reference of a task supersedes the one held, a new session drops them all") {
  wbc::daemon::ReferenceGate gate;
  gate.Hold(Reference("left", 1));
  const auto superseded = gate.Hold(Reference("left", 5));
  REQUIRE(superseded.has_value());
  CHECK(superseded->utime == 1);
  CHECK(gate.open() == 1);
  REQUIRE(gate.StartCheck() != nullptr);
  gate.Hold(Reference("right", 6));
  const auto dropped = gate.DropAll();
  CHECK(dropped.size() == 2);
  CHECK_FALSE(gate.checking());
  CHECK(gate.open() == 0);
  CHECK(gate.Answered(5).empty());  // the late answer finds no batch
}
