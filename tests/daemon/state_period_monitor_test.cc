#include "daemon/state_period_monitor.h"

#include <cstdint>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

namespace wbc::daemon {
namespace {

constexpr int kInARow = StatePeriodMonitor::kMismatchedInARow;

// Feeds `count` states `period_us` apart after `*utime`; returns how many
// fault texts came back (the last in *text).
int Feed(StatePeriodMonitor& m, int64_t* utime, int64_t period_us, int count,
         std::string* text = nullptr) {
  int reports = 0;
  for (int i = 0; i < count; ++i) {
    *utime += period_us;
    const std::string fault = m.Observe(*utime);
    if (!fault.empty()) {
      ++reports;
      if (text) *text = fault;
    }
  }
  return reports;
}

TEST_CASE("states one control_dt apart, with jitter and single lost ones, are fine", "[daemon]") {
  StatePeriodMonitor m(0.001);
  int64_t t = 0;
  CHECK(Feed(m, &t, 1000, 500) == 0);
  for (int i = 0; i < 300; ++i) {
    CHECK(Feed(m, &t, i % 2 ? 800 : 1200, 1) == 0);  // +-20 % jitter
  }
  for (int i = 0; i < 50; ++i) {
    CHECK(Feed(m, &t, 2000, 1) == 0);  // a lost state every other one...
    CHECK(Feed(m, &t, 1000, 1) == 0);  // ...is not a period
  }
}

TEST_CASE("a stream at half the control rate is reported once, after the count", "[daemon]") {
  StatePeriodMonitor m(0.001);
  int64_t t = 0;
  Feed(m, &t, 1000, 10);
  CHECK(Feed(m, &t, 2000, kInARow - 1) == 0);
  std::string text;
  CHECK(Feed(m, &t, 2000, 1, &text) == 1);
  CHECK_THAT(text, Catch::Contains("period 2 ms"));
  CHECK_THAT(text, Catch::Contains("control_dt is 1 ms"));
  CHECK(Feed(m, &t, 2000, 5 * kInARow) == 0);  // once, not per state
  // Back at the right period, then wrong again: reported again.
  CHECK(Feed(m, &t, 1000, 1) == 0);
  CHECK(Feed(m, &t, 500, kInARow) == 1);
}

TEST_CASE("a clock that stands still or goes back restarts the count", "[daemon]") {
  StatePeriodMonitor m(0.001);
  int64_t t = 1000000;
  CHECK(Feed(m, &t, 2000, kInARow - 1) == 0);
  CHECK(m.Observe(t).empty());  // the same utime again
  CHECK(Feed(m, &t, 2000, kInARow - 1) == 0);
  t = 0;  // the source restarted
  CHECK(m.Observe(t).empty());
  CHECK(Feed(m, &t, 2000, kInARow - 1) == 0);
  CHECK(Feed(m, &t, 2000, 1) == 1);
  t = 0;  // restarted again, at the same wrong period: reported again
  CHECK(m.Observe(t).empty());
  CHECK(Feed(m, &t, 2000, kInARow) == 1);
}

TEST_CASE("the monitor refuses a control_dt that is not > 0", "[daemon]") {
  CHECK_THROWS_AS(StatePeriodMonitor(0.0), std::invalid_argument);
  CHECK_THROWS_AS(StatePeriodMonitor(-0.001), std::invalid_argument);
}

}  // namespace
}  // namespace wbc::daemon
