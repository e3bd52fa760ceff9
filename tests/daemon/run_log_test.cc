// RunLog, wbcd's event lines and exit summary: one line per event (first
// state, stale and resumed, fault and relaxation periods by kind), the
// rate limit on periods that change every tick, the summary's counters and
// tick times, and no allocation while a period goes on.

#include "daemon/run_log.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "daemon/controller.h"
#include "tests/support/malloc_counter.h"
#include "wbc/joint_command_t.hpp"

namespace wbc::daemon {
namespace {

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Ticks at 1 kHz of state time (utime = tick ms), tracking, no fault.
struct Feed {
  Feed() {
    status.mode = wbc::joint_command_t::MODE_TRACK;
    status.relaxed = false;
    status.state_seq = 0;
  }
  // One tick with this fault (and relaxation), tick_us of tick time.
  void Tick(const std::string& fault = "", std::vector<std::string> relaxed = {},
            double tick_us = 100.0) {
    status.utime = next_ms * 1000;
    status.state_seq = next_ms;
    ++next_ms;
    status.fault = fault;
    status.relaxed = !relaxed.empty();
    status.tick_time_us = tick_us;
    relaxed_names = std::move(relaxed);
    log.Tick(status, relaxed_names);
  }
  // The lines printed since the last call.
  std::string Take() {
    std::string text = out.str();
    out.str("");
    return text;
  }
  std::ostringstream out;
  RunLog log{out};
  wbc::controller_status_t status{};
  std::vector<std::string> relaxed_names;
  int64_t next_ms = 0;
};

TEST_CASE("the kind of a fault is its text without its numbers", "[daemon]") {
  CHECK(RunLog::SameKind("torque: LKneeSag predicted 21.03 N m outside its limits [-20.00, 20.00]",
                         "torque: LKneeSag predicted -20.5 N m outside its limits [-20.00, 20.00]"));
  CHECK_FALSE(RunLog::SameKind("torque: LKneeSag predicted 21.03 N m", "torque: RKneeSag predicted 21.03 N m"));
  // A digit in a name is part of the name.
  CHECK_FALSE(RunLog::SameKind("torque: LWrj1 predicted 4.2 N m", "torque: LWrj2 predicted 4.2 N m"));
  CHECK(RunLog::SameKind("stack infeasible: holding", "stack infeasible: holding"));
  CHECK_FALSE(RunLog::SameKind("stack infeasible: holding", "stack max_iterations: holding"));
  CHECK_FALSE(RunLog::SameKind("a 1", "a 1 b"));
  CHECK_FALSE(RunLog::SameKind("", "a"));
}

TEST_CASE("the first state answered is one line", "[daemon]") {
  Feed f;
  f.next_ms = 7;
  f.Tick();
  CHECK(f.Take() == "wbcd: first state answered: seq 7 at t = 0.007 s\n");
  for (int k = 0; k < 10; ++k) f.Tick();
  CHECK(f.Take().empty());
}

TEST_CASE("a fault period is a line when it begins, changes kind and ends, with its ticks",
          "[daemon]") {
  Feed f;
  f.Tick();
  f.Take();
  // 30 ticks of a knee fault whose numbers change every tick: one line.
  for (int k = 0; k < 30; ++k) {
    f.Tick("torque: LKneeSag predicted " + std::to_string(20.1 + 0.01 * k) +
           " N m outside its limits [-20.00, 20.00]");
  }
  std::string text = f.Take();
  CHECK(Lines(text) == 1);
  CHECK_THAT(text, Catch::StartsWith("wbcd: tick 2 at t = 0.001 s: torque: LKneeSag predicted 20.1"));
  // Another kind: one line naming how long the first lasted.
  for (int k = 0; k < 4; ++k) f.Tick("stack infeasible: holding");
  text = f.Take();
  CHECK(Lines(text) == 1);
  CHECK_THAT(text, Catch::Contains("tick 32 at t = 0.031 s: stack infeasible: holding "
                                   "(the previous fault lasted 30 ticks)"));
  f.Tick();
  CHECK(f.Take() == "wbcd: tick 36 at t = 0.035 s: fault cleared after 4 ticks\n");
  for (int k = 0; k < 10; ++k) f.Tick();
  CHECK(f.Take().empty());
  const RunSummary s = f.log.Summary();
  CHECK(s.ticks == 46);
  CHECK(s.fault_ticks == 34);
  CHECK(s.relaxed_ticks == 0);
}

TEST_CASE("a relaxation is a period of its own, not a fault", "[daemon]") {
  Feed f;
  f.Tick();
  f.Take();
  const std::string notice = std::string(kRelaxedFault) + " velocity_limits";
  for (int k = 0; k < 5; ++k) f.Tick(notice, {"velocity_limits"});
  CHECK(f.Take() == "wbcd: tick 2 at t = 0.001 s: stack relaxed velocity_limits\n");
  // Other constraints relaxed, and a torque fault beside it: a line for each.
  f.Tick("torque: LKneeSag predicted 21.00 N m outside its limits [-20.00, 20.00]",
         {"torque_limits"});
  const std::string text = f.Take();
  CHECK(Lines(text) == 2);
  CHECK_THAT(text, Catch::Contains("s: torque: LKneeSag predicted 21.00"));
  CHECK_THAT(text, Catch::Contains("s: stack relaxed torque_limits (the previous relaxation "
                                   "lasted 5 ticks)"));
  f.Tick();
  CHECK_THAT(f.Take(), Catch::Contains("fault cleared after 1 tick\n") &&
                           Catch::Contains("stack no longer relaxed after 1 tick\n"));
  const RunSummary s = f.log.Summary();
  CHECK(s.relaxed_ticks == 6);
  CHECK(s.fault_ticks == 1);
}

TEST_CASE("a fault that comes and goes every tick is held to a few lines a second", "[daemon]") {
  Feed f;
  f.Tick();
  f.Take();
  // Almost 2 s of state time, the fault on every other tick, ending clear.
  for (int k = 0; k < 1990; ++k) f.Tick(k % 2 == 0 ? "stack infeasible: holding" : "");
  std::string text = f.Take();
  // kMaxLinesPerSecond in each of the two seconds.
  CHECK(Lines(text) == 2 * RunLog::kMaxLinesPerSecond);
  CHECK_THAT(text, Catch::Contains("earlier fault changes not shown"));
  f.log.Finish();
  text = f.Take();
  CHECK(Lines(text) == 1);
  CHECK_THAT(text, Catch::Contains("later fault changes not shown; at exit: no fault"));
  f.log.Finish();
  CHECK(f.Take().empty());
  CHECK(f.log.Summary().fault_ticks == 995);
}

TEST_CASE("stale and resumed streams are a line each and counted", "[daemon]") {
  Feed f;
  f.Tick();
  f.Take();
  f.log.StreamStale(1500000, 101.7);
  CHECK(f.Take() ==
        "wbcd: state stream stale: no WBC_STATE for 101 ms after t = 1.500 s; holding (stale "
        "period 1)\n");
  f.log.StreamResumed(2000000, 0.6554);
  CHECK(f.Take() ==
        "wbcd: state stream resumed at t = 2.000 s after 0.655 s without states; restarting "
        "from the measured state\n");
  f.log.StreamStale(2500000, 100.2);
  CHECK_THAT(f.Take(), Catch::Contains("(stale period 2)"));
  CHECK(f.log.Summary().stale_periods == 2);
}

TEST_CASE("the summary counts ticks, refusals, holds and gives the tick time's median and max",
          "[daemon]") {
  Feed f;
  CHECK(f.log.Summary().ticks == 0);
  CHECK(f.log.Summary().tick_median_us == 0.0);
  // 101 ticks: 50 at 100 us, 50 at 300 us, one of 2000 us: median 300 us.
  for (int k = 0; k < 50; ++k) f.Tick("", {}, 100.0);
  for (int k = 0; k < 50; ++k) f.Tick("", {}, 300.0);
  f.status.mode = wbc::joint_command_t::MODE_HOLD;
  f.Tick("stack infeasible: holding", {}, 2000.0);
  f.log.StateRefused();
  f.log.StateRefused();
  f.log.ReferenceRefused();
  const RunSummary s = f.log.Summary();
  CHECK(s.ticks == 101);
  CHECK(s.hold_ticks == 1);
  CHECK(s.fault_ticks == 1);
  CHECK(s.states_refused == 2);
  CHECK(s.references_refused == 1);
  CHECK(s.tick_median_us == Approx(300.0).epsilon(0.01));
  CHECK(s.tick_max_us == 2000.0);
  CHECK(f.log.SummaryLine() ==
        "wbcd: ticks=101 states_refused=2 references_refused=1 stale_periods=0 hold_ticks=1 "
        "relaxed_ticks=0 fault_ticks=1 tick_median=" +
            [&] {
              char text[32];
              std::snprintf(text, sizeof(text), "%.1f", s.tick_median_us);
              return std::string(text);
            }() +
            " us tick_max=2000.0 us");
}

TEST_CASE("ticks allocate nothing while a fault or a relaxation goes on", "[daemon]") {
  Feed f;
  const std::string a = "torque: LKneeSag predicted 21.03 N m outside its limits [-20.00, 20.00]";
  const std::string b = "torque: LKneeSag predicted 21.47 N m outside its limits [-20.00, 20.00]";
  const std::string notice = std::string(kRelaxedFault) + " velocity_limits";
  const std::vector<std::string> relaxed{"velocity_limits"};
  wbc::controller_status_t status{};
  status.mode = wbc::joint_command_t::MODE_TRACK;
  status.tick_time_us = 150.0;
  status.fault.reserve(256);
  status.utime = 0;
  status.relaxed = false;
  const std::vector<std::string> none;
  f.log.Tick(status, none);  // the first state's line
  status.fault = a;
  f.log.Tick(status, none);  // the fault's line
  const long steady = test::CountAllocations([&] {
    for (int k = 0; k < 100; ++k) {
      status.utime += 1000;
      status.fault.assign(k % 2 ? a : b);
      status.tick_time_us = 100.0 + k;
      f.log.Tick(status, none);
    }
  });
  CHECK(steady == 0);
  status.fault.assign(notice);
  status.relaxed = true;
  f.log.Tick(status, relaxed);  // the fault ends, the relaxation begins
  const long relaxing = test::CountAllocations([&] {
    for (int k = 0; k < 100; ++k) {
      status.utime += 1000;
      f.log.Tick(status, relaxed);
    }
  });
  CHECK(relaxing == 0);
  CHECK(Lines(f.Take()) == 4);
}

}  // namespace
}  // namespace wbc::daemon
