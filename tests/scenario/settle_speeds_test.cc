// SettleSpeeds: the raw speeds without a filter, the noise's spread cut by
// the low-pass, a real motion still seen.

#include "scenario/settle_speeds.h"

#include <random>

#include <catch2/catch.hpp>

namespace wbc::scenario {
namespace {

wbc::robot_state_t State(int64_t utime, std::vector<double> qd, double vx) {
  wbc::robot_state_t s{};
  s.utime = utime;
  s.num_joints = static_cast<int32_t>(qd.size());
  s.qd = std::move(qd);
  s.base_linear_velocity[0] = vx;
  return s;
}

TEST_CASE("settle speeds: as measured without a filter, the largest joint named",
          "[scenario][settle]") {
  SettleSpeeds speeds(0.0);
  speeds.Update(State(0, {0.1, -0.3, 0.2}, 0.0));
  speeds.Update(State(1000, {0.01, 0.02, -0.05}, 0.3));
  CHECK(speeds.max_joint_speed() == 0.05);
  CHECK(speeds.fastest_joint() == 2);
  CHECK(speeds.base_speed() == 0.3);
}

TEST_CASE("settle speeds: a 50 ms low-pass takes 0.01 rad/s noise below 0.01 and keeps a motion",
          "[scenario][settle]") {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  SettleSpeeds filtered(0.05), raw(0.0);
  double worst_filtered = 0.0, worst_raw = 0.0;
  for (int k = 0; k < 2000; ++k) {
    std::vector<double> qd(29);
    for (double& v : qd) v = noise(rng);
    const auto state = State(1000 * k, qd, noise(rng));
    filtered.Update(state);
    raw.Update(state);
    if (k < 200) continue;  // the filter's start
    worst_filtered = std::max(worst_filtered, filtered.max_joint_speed());
    worst_raw = std::max(worst_raw, raw.max_joint_speed());
  }
  CHECK(worst_raw > 0.03);
  CHECK(worst_filtered < 0.01);
  for (int k = 2000; k < 2300; ++k) filtered.Update(State(1000 * k, std::vector<double>(29, 0.1), 0.0));
  CHECK(filtered.max_joint_speed() == Approx(0.1).epsilon(0.01));
}

}  // namespace
}  // namespace wbc::scenario
