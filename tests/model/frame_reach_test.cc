// FrameReach bounds the distance of two frames over every configuration:
// sampled configurations never exceed it, and it is not loose beyond the
// chain's own length (at home, a stretched arm comes close to it).

#include <random>

#include <catch2/catch.hpp>

#include "model/frame_reach.h"
#include "tests/support/coman.h"

namespace wbc::model {
namespace {

TEST_CASE("no configuration puts two frames further apart than FrameReach", "[frame_reach]") {
  auto robot = test::LoadComan();
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"l_sole", "l_wrist"}, {"r_sole", "l_wrist"}, {"l_sole", "Waist"},
      {"l_sole", "r_sole"},  {"Waist", "r_wrist"},  {"l_wrist", "r_wrist"}};
  std::mt19937 rng(7);
  for (const auto& [a, b] : pairs) {
    const int fa = robot->FrameIndex(a), fb = robot->FrameIndex(b);
    const double reach = FrameReach(*robot, fa, fb);
    INFO(a << " - " << b << ": reach " << reach);
    CHECK(FrameReach(*robot, fb, fa) == Approx(reach));
    double farthest = 0.0;
    for (int i = 0; i < 2000; ++i) {
      robot->UpdateFramePoses(test::RandomConfiguration(*robot, rng, 0.0));
      farthest = std::max(farthest, (robot->FramePose(fa).translation() - robot->FramePose(fb).translation()).norm());
    }
    CHECK(farthest <= reach);
    // The bound is the chain's length, not a loose multiple of it.
    CHECK(farthest > 0.6 * reach);
  }
  CHECK(FrameReach(*robot, robot->FrameIndex("Waist"), robot->FrameIndex("Waist")) == 0.0);
}

}  // namespace
}  // namespace wbc::model
