// TrajectorySequence: segments sampled at the ticks, a move handed over to
// the next without a zero-velocity tick, the reference continuous whenever
// a new segment starts.

#include "daemon/trajectory_sequence.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

namespace wbc::daemon {
namespace {

using Target = TrajectorySequence::Target;

constexpr double kDt = 0.001;           // s, the control period
constexpr int64_t kPeriodUs = 1000;     // the same in state-clock microseconds

// The time of tick k as the daemon computes it from a state's utime.
double TickTime(int64_t base_us, int k) { return static_cast<double>(base_us + k * kPeriodUs) * 1e-6; }

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

struct Tick {
  double t_s;
  Target target;
};

// Samples ticks first..last (inclusive) into *ticks; requires every sample.
void SampleTicks(TrajectorySequence* sequence, int64_t base_us, int first, int last,
                 std::vector<Tick>* ticks) {
  for (int k = first; k <= last; ++k) {
    Tick tick{TickTime(base_us, k), {}};
    REQUIRE(sequence->Sample(tick.t_s, &tick.target));
    ticks->push_back(tick);
  }
}

// No tick between the first and the last of `ticks` has a zero twist, and
// the target moves at most max_step_m from one tick to the next.
void CheckNoNotch(const std::vector<Tick>& ticks, double max_step_m) {
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    INFO("tick " << i << " at t = " << ticks[i].t_s);
    CHECK(ticks[i].target.twist.head<3>().norm() > 1e-9);
    if (i > 0) {
      CHECK((ticks[i].target.X.translation() - ticks[i - 1].target.X.translation()).norm() <=
            max_step_m);
    }
  }
}

TEST_CASE("a lone move: its last tick samples its end, the next holds the goal at rest",
          "[daemon]") {
  TrajectorySequence sequence;
  Target target;
  CHECK(sequence.idle());
  CHECK_FALSE(sequence.Sample(0.0, &target));  // nothing to set before a reference

  const Eigen::Isometry3d start = At(0.2, 0.1, 0.8), goal = At(0.2, 0.1, 0.78);
  const int64_t base_us = 5000000;
  sequence.Start(goal, 0.02, TrajectoryProfile::kLinear, TickTime(base_us, 0), kDt, start);
  std::vector<Tick> ticks;
  SampleTicks(&sequence, base_us, 1, 20, &ticks);
  const Eigen::Vector3d v(0.0, 0.0, -1.0);  // 2 cm in 20 ms
  for (const Tick& tick : ticks) CHECK(tick.target.twist.head<3>().isApprox(v));
  CHECK(ticks.back().target.X.isApprox(goal));  // tick 20, the end
  CheckNoNotch(ticks, 1.0 * kDt + 1e-12);

  REQUIRE(sequence.Sample(TickTime(base_us, 21), &target));  // the hold tick
  CHECK(target.X.isApprox(goal));
  CHECK(target.twist.isZero());
  CHECK(target.acceleration.isZero());
  CHECK(sequence.idle());
  CHECK_FALSE(sequence.Sample(TickTime(base_us, 22), &target));
}

TEST_CASE("consecutive moves join: the twist goes from one to the next with no zero tick",
          "[daemon]") {
  // Times since the Unix epoch as well as from t = 0, and start ticks whose
  // end t0 + T rounds either way around the tick it falls on.
  const int64_t bases_us[] = {0, 1234567000, 1700000000123000};
  for (int64_t base_us : bases_us) {
    for (int k0 = 0; k0 < 12; ++k0) {
      INFO("base " << base_us << " us, first move at tick " << k0);
      TrajectorySequence sequence;
      const Eigen::Isometry3d home = At(0.2, 0.1, 0.8);
      const Eigen::Isometry3d down = At(0.2, 0.1, 0.78);
      const Eigen::Isometry3d further = At(0.2, 0.1, 0.77);
      std::vector<Tick> ticks;
      // Down 2 cm in 20 ms, then (the reference handled at the tick its
      // predecessor ends, as wbc-scenario sends it) 1 cm more in 20 ms.
      sequence.Start(down, 0.02, TrajectoryProfile::kLinear, TickTime(base_us, k0), kDt, home);
      SampleTicks(&sequence, base_us, k0 + 1, k0 + 20, &ticks);
      sequence.Start(further, 0.02, TrajectoryProfile::kLinear, TickTime(base_us, k0 + 20), kDt,
                     ticks.back().target.X);
      CHECK(sequence.joined());
      CHECK(sequence.segment().t0_s() == TickTime(base_us, k0) + 0.02);  // the end, not now
      CHECK(sequence.segment().start().isApprox(down));
      SampleTicks(&sequence, base_us, k0 + 21, k0 + 40, &ticks);
      // One period of motion at 1 m/s, give or take what seconds since the
      // epoch resolve in a double (2.4e-7 s).
      CheckNoNotch(ticks, 1.0 * kDt + 1e-6);
      CHECK(ticks[19].target.twist.z() == Approx(-1.0));  // the first move's end
      CHECK(ticks[20].target.twist.z() == Approx(-0.5));  // the second's first tick
      CHECK(ticks.back().target.X.isApprox(further, 1e-9));
    }
  }
}

TEST_CASE("a move ending between two ticks hands over at the tick after its end", "[daemon]") {
  TrajectorySequence sequence;
  const Eigen::Isometry3d home = At(0.0, 0.0, 1.0), low = At(0.0, 0.0, 0.9805);
  std::vector<Tick> ticks;
  // 19.5 ms: its end falls half-way between ticks 19 and 20.
  sequence.Start(low, 0.0195, TrajectoryProfile::kLinear, 0.0, kDt, home);
  SampleTicks(&sequence, 0, 1, 20, &ticks);
  CHECK(ticks.back().target.X.isApprox(low));             // tick 20: the end...
  CHECK(ticks.back().target.twist.z() == Approx(-1.0));   // ...with the end's twist
  sequence.Start(home, 0.0195, TrajectoryProfile::kLinear, TickTime(0, 20), kDt, low);
  CHECK(sequence.joined());
  CHECK(sequence.segment().t0_s() == 0.0195);
  SampleTicks(&sequence, 0, 21, 39, &ticks);
  // Tick 21 samples the second move 1.5 ms after its start: a step of at
  // most two periods of its motion, never a jump.
  CheckNoNotch(ticks, 2.0 * kDt + 1e-9);
  CHECK(ticks[20].target.X.translation().z() == Approx(0.9805 + 0.0015));
  CHECK(ticks[20].target.twist.z() == Approx(1.0));
}

TEST_CASE("a move replacing one midway starts from the current reference at now", "[daemon]") {
  TrajectorySequence sequence;
  const Eigen::Isometry3d home = At(0.0, 0.0, 1.0);
  std::vector<Tick> ticks;
  sequence.Start(At(0.0, 0.0, 0.98), 0.02, TrajectoryProfile::kLinear, 0.0, kDt, home);
  SampleTicks(&sequence, 0, 1, 10, &ticks);
  const double now = TickTime(0, 10);
  sequence.Start(At(0.01, 0.0, 1.0), 0.01, TrajectoryProfile::kMinimumJerk, now, kDt, home);
  CHECK_FALSE(sequence.joined());
  CHECK(sequence.segment().t0_s() == now);
  CHECK(sequence.segment().start().isApprox(ticks.back().target.X));  // z = 0.99 at tick 10
  CHECK(sequence.segment().start().translation().z() == Approx(0.99));
  Tick next{TickTime(0, 11), {}};
  REQUIRE(sequence.Sample(next.t_s, &next.target));
  // One period into a minimum-jerk move: s(0.1) = 0.86 % of its 1.4 cm.
  CHECK((next.target.X.translation() - ticks.back().target.X.translation()).norm() ==
        Approx(0.00856 * std::sqrt(2.0) * 0.01).epsilon(1e-3));
}

TEST_CASE("a move arriving after the hold tick starts at now from the held goal", "[daemon]") {
  TrajectorySequence sequence;
  const Eigen::Isometry3d home = At(0.0, 0.0, 1.0), low = At(0.0, 0.0, 0.98);
  std::vector<Tick> ticks;
  sequence.Start(low, 0.02, TrajectoryProfile::kLinear, 0.0, kDt, home);
  SampleTicks(&sequence, 0, 1, 21, &ticks);  // tick 21 holds
  CHECK(ticks.back().target.twist.isZero());
  CHECK(sequence.idle());
  // One period after the end, but the hold tick has come: joining now would
  // put the reference a period along the new move at once.
  sequence.Start(home, 0.02, TrajectoryProfile::kLinear, TickTime(0, 21), kDt, low);
  CHECK_FALSE(sequence.joined());
  CHECK(sequence.segment().t0_s() == TickTime(0, 21));
  CHECK(sequence.segment().start().isApprox(low));
  // Long after, from what the task holds.
  TrajectorySequence later;
  later.Start(low, 0.02, TrajectoryProfile::kLinear, 0.0, kDt, home);
  Target target;
  REQUIRE(later.Sample(0.02, &target));  // the last tick, and no tick since
  later.Start(home, 0.02, TrajectoryProfile::kLinear, 0.5, kDt, low);
  CHECK_FALSE(later.joined());
  CHECK(later.segment().t0_s() == 0.5);
  CHECK(later.segment().start().isApprox(low));
}

TEST_CASE("a pose never joins, and a move after a pose starts from it", "[daemon]") {
  TrajectorySequence sequence;
  const Eigen::Isometry3d home = At(0.0, 0.0, 1.0), pose = At(0.1, 0.0, 1.0);
  Target target;
  sequence.Start(pose, 0.0, TrajectoryProfile::kLinear, 0.0, kDt, home);
  REQUIRE(sequence.Sample(0.001, &target));
  CHECK(target.X.isApprox(pose));
  CHECK(target.twist.isZero());
  sequence.Start(home, 0.02, TrajectoryProfile::kLinear, 0.001, kDt, home);
  CHECK_FALSE(sequence.joined());
  CHECK(sequence.segment().t0_s() == 0.001);
  CHECK(sequence.segment().start().isApprox(pose));  // not the stale X_held

  // A move to a pose at its hand-over tick: the pose, now.
  TrajectorySequence moved;
  moved.Start(pose, 0.02, TrajectoryProfile::kLinear, 0.0, kDt, home);
  REQUIRE(moved.Sample(0.02, &target));
  moved.Start(home, 0.0, TrajectoryProfile::kLinear, 0.02, kDt, pose);
  CHECK_FALSE(moved.joined());
  REQUIRE(moved.Sample(0.021, &target));
  CHECK(target.X.isApprox(home));
}

TEST_CASE("the same tick sampled twice changes nothing", "[daemon]") {
  TrajectorySequence sequence;
  const Eigen::Isometry3d home = At(0.0, 0.0, 1.0), low = At(0.0, 0.0, 0.98);
  sequence.Start(low, 0.02, TrajectoryProfile::kLinear, 0.0, kDt, home);
  Target first, second;
  REQUIRE(sequence.Sample(0.02, &first));
  REQUIRE(sequence.Sample(0.02, &second));  // still the last tick, not the hold
  CHECK(second.twist == first.twist);
  CHECK_FALSE(sequence.idle());
}

TEST_CASE("minimum-jerk moves hand over at rest, with the acceleration of the profile",
          "[daemon]") {
  TrajectorySequence sequence;
  const Eigen::Isometry3d home = At(0.0, 0.0, 1.0), low = At(0.0, 0.0, 0.98);
  std::vector<Tick> ticks;
  sequence.Start(low, 0.02, TrajectoryProfile::kMinimumJerk, 0.0, kDt, home);
  SampleTicks(&sequence, 0, 1, 20, &ticks);
  sequence.Start(home, 0.02, TrajectoryProfile::kMinimumJerk, 0.02, kDt, low);
  CHECK(sequence.joined());
  SampleTicks(&sequence, 0, 21, 40, &ticks);
  CHECK(ticks[19].target.X.isApprox(low));
  CHECK(ticks[19].target.twist.isZero());         // the profile's own rest
  CHECK(ticks[19].target.acceleration.isZero());
  CHECK(ticks[9].target.twist.z() == Approx(-1.875));  // tick 10, mid-way: 1.875 x 1 m/s
  CHECK(ticks[4].target.acceleration.z() < 0.0);  // speeding up downwards
  CHECK(ticks[15].target.acceleration.z() > 0.0);  // braking
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    CHECK((ticks[i].target.X.translation() - ticks[i - 1].target.X.translation()).norm() <
          1.875 * kDt + 1e-9);
  }
}

}  // namespace
}  // namespace wbc::daemon
