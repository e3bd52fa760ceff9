// FallDetector: tilt and height against the starting pose, latched.

#include "supervisor/fall_detector.h"

#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

namespace wbc::supervisor {
namespace {

// The base pitched by `angle` about y (w, x, y, z).
struct Pose {
  double p[3];
  double q[4];
};
Pose Pitched(double height, double angle) {
  return {{0.1, -0.2, height}, {std::cos(angle / 2), 0.0, std::sin(angle / 2), 0.0}};
}

TEST_CASE("a standing, squatting or leaning base has not fallen, tilted or sunk it has, for good",
          "[sim][fall]") {
  FallDetector fall{FallLimits()};  // 45 deg, 0.6 of the starting height
  Pose start = Pitched(0.48, 0.0);
  CHECK_FALSE(fall.Update(start.p, start.q));
  CHECK(fall.start_height_m() == 0.48);
  for (const Pose& ok : {Pitched(0.30, 0.0), Pitched(0.48, 0.7), Pitched(0.29, -0.7)}) {
    CHECK_FALSE(fall.Update(ok.p, ok.q));
  }
  SECTION("tilted past the limit") {
    Pose tilted = Pitched(0.45, 0.8);
    CHECK(fall.Update(tilted.p, tilted.q));
  }
  SECTION("sunk below the fraction") {
    Pose low = Pitched(0.28, 0.0);
    CHECK(fall.Update(low.p, low.q));
  }
  SECTION("a non-finite height") {
    Pose nan = Pitched(std::nan(""), 0.0);
    CHECK(fall.Update(nan.p, nan.q));
  }
  CHECK(fall.Update(start.p, start.q));  // latched
  CHECK(fall.fallen());
}

TEST_CASE("fall limits outside their ranges are refused", "[sim][fall]") {
  CHECK_THROWS_AS(FallDetector(FallLimits{0.0, 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(FallDetector(FallLimits{4.0, 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(FallDetector(FallLimits{1.0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace wbc::supervisor
