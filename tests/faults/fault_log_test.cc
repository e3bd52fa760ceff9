// FaultLog: counts per kind, the recent texts, a rate-limited stderr, and
// bounded memory whatever arrives.

#include <algorithm>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "faults/fault_log.h"
#include "faults/status_faults.h"
#include "tests/support/malloc_counter.h"

namespace wbc::faults {
namespace {

double g_now_s = 0.0;
double FakeClock() { return g_now_s; }

int Lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

TEST_CASE("faults are counted per kind and written 1st, 2nd, 4th, 8th ... of each kind", "[fault_log]") {
  std::ostringstream err;
  g_now_s = 0.0;
  FaultLog log("wbcd", &err, &FakeClock);
  for (int i = 1; i <= 9; ++i) {
    g_now_s += 1.0;  // never the global rate limit here
    log.Report("utime_leap", "state seq " + std::to_string(i) + " refused");
  }
  log.Report("reference_refused", "reference for 'x' refused");
  CHECK(log.count("utime_leap") == 9);
  CHECK(log.count("reference_refused") == 1);
  CHECK(log.count("never") == 0);
  CHECK(log.total() == 10);
  CHECK(Lines(err.str()) == 5);  // #1, #2, #4, #8 and the reference
  CHECK_THAT(err.str(), Catch::Contains("wbcd: state seq 8 refused (utime_leap #8)"));
  CHECK_THAT(err.str(), !Catch::Contains("state seq 3 "));
  CHECK(log.SummaryLine() == "faults: utime_leap=9 reference_refused=1 (5 not logged)");
  // Recent texts, oldest first.
  REQUIRE(log.num_recent() == FaultLog::kMaxRecent);
  CHECK(log.recent(FaultLog::kMaxRecent - 1) == "reference for 'x' refused");
  CHECK(log.recent(0) == "state seq 3 refused");
}

TEST_CASE("at most kMaxLinesPerSecond lines a second, the next says how many were held back", "[fault_log]") {
  std::ostringstream err;
  g_now_s = 100.0;
  FaultLog log("wbc-sim", &err, &FakeClock);
  // Distinct kinds, each a first: only the rate limit holds them back.
  static const char* kinds[] = {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "m",
                                "n", "o", "p", "q", "r", "s", "t", "u", "v", "w", "x", "y"};
  for (const char* kind : kinds) log.Report(kind, std::string("fault ") + kind);
  CHECK(Lines(err.str()) == FaultLog::kMaxLinesPerSecond);
  g_now_s += 1.0;
  CHECK(log.Report("z", "fault z"));
  CHECK_THAT(err.str(), Catch::Contains("wbc-sim: fault z [5 more not shown]"));
}

TEST_CASE("kinds beyond kMaxKinds are counted as other, texts are cut, memory stays put", "[fault_log]") {
  FaultLog log("wbcd", nullptr);
  static std::vector<std::string> names;
  for (int i = 0; i < 100; ++i) names.push_back("kind" + std::to_string(i));
  for (const std::string& n : names) log.Report(n.c_str(), "x");
  CHECK(log.num_kinds() == FaultLog::kMaxKinds);
  CHECK(std::string(log.kind(FaultLog::kMaxKinds - 1)) == "other");
  CHECK(log.count(FaultLog::kMaxKinds - 1) == 100 - (FaultLog::kMaxKinds - 1));
  const std::string long_text(1000, 'y');
  log.Report("kind0", long_text);
  CHECK(log.recent(log.num_recent() - 1).size() == FaultLog::kMaxTextLength);
  // Warm: a flood of faults allocates nothing.
  CHECK(test::CountAllocations([&] {
          for (int i = 0; i < 1000; ++i) log.Report(names[i % 100].c_str(), long_text);
        }) == 0);
}

TEST_CASE("a status gets the counts and the recent texts, and refilling it allocates nothing", "[fault_log]") {
  FaultLog log("wbcd", nullptr);
  log.Report("utime_leap", "one");
  log.Report("reference_refused", "two");
  log.Report("utime_leap", "three");
  wbc::controller_status_t status{};
  FillStatusFaults(log, &status);
  REQUIRE(status.num_fault_kinds == 2);
  CHECK(status.fault_kind == std::vector<std::string>{"utime_leap", "reference_refused"});
  CHECK(status.fault_count == std::vector<int64_t>{2, 1});
  CHECK(status.recent_fault == std::vector<std::string>{"one", "two", "three"});
  CHECK(test::CountAllocations([&] { FillStatusFaults(log, &status); }) == 0);
}

}  // namespace
}  // namespace wbc::faults
