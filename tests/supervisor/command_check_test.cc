#include "supervisor/command_check.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <utility>

#include "tests/support/bus_fixtures.h"

namespace wbc::supervisor {
namespace {

const std::vector<std::string> kNames = {"WaistLat", "WaistSag", "WaistYaw", "RHipSag"};

TEST_CASE("CheckCommand accepts a well-formed command in the bus order", "[sim][command]") {
  for (int8_t mode : {wbc::joint_command_t::MODE_HOLD, wbc::joint_command_t::MODE_TRACK,
                      wbc::joint_command_t::MODE_DAMP}) {
    auto cmd = test::MakeCommand(kNames);
    cmd.mode = mode;
    CHECK(CheckCommand(cmd, kNames).empty());
  }
}

TEST_CASE("CheckCommand rejects a different joint order, never reorders", "[sim][command]") {
  auto cmd = test::MakeCommand(kNames);
  std::swap(cmd.joint_name[1], cmd.joint_name[2]);
  const std::string problem = CheckCommand(cmd, kNames);
  REQUIRE_FALSE(problem.empty());
  CHECK(problem.find("joint_name[1]") != std::string::npos);
  CHECK(problem.find("WaistSag") != std::string::npos);

  auto renamed = test::MakeCommand(kNames);
  renamed.joint_name[3] = "LHipSag";
  CHECK_FALSE(CheckCommand(renamed, kNames).empty());
}

TEST_CASE("CheckCommand rejects wrong array sizes", "[sim][command]") {
  SECTION("fewer joints than the robot") {
    const std::vector<std::string> three(kNames.begin(), kNames.end() - 1);
    auto cmd = test::MakeCommand(three);
    CHECK(CheckCommand(cmd, kNames).find("num_joints") != std::string::npos);
  }
  SECTION("an array shorter than num_joints") {
    auto cmd = test::MakeCommand(kNames);
    cmd.kd.pop_back();
    CHECK_FALSE(CheckCommand(cmd, kNames).empty());
  }
  SECTION("negative num_joints") {
    auto cmd = test::MakeCommand(kNames);
    cmd.num_joints = -1;
    CHECK_FALSE(CheckCommand(cmd, kNames).empty());
  }
}

TEST_CASE("CheckCommand rejects non-finite values in every array", "[sim][command]") {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity()};
  for (double value : bad) {
    for (int array = 0; array < 5; ++array) {
      auto cmd = test::MakeCommand(kNames);
      std::vector<double>* arrays[] = {&cmd.q_ref, &cmd.qd_ref, &cmd.tau_ff, &cmd.kp, &cmd.kd};
      (*arrays[array])[2] = value;
      const std::string problem = CheckCommand(cmd, kNames);
      INFO("array " << array << " value " << value);
      REQUIRE_FALSE(problem.empty());
      CHECK(problem.find("not finite") != std::string::npos);
    }
  }
}

TEST_CASE("CheckCommand rejects negative gains and unknown modes", "[sim][command]") {
  auto cmd = test::MakeCommand(kNames);
  cmd.kp[0] = -1.0;
  CHECK_FALSE(CheckCommand(cmd, kNames).empty());
  auto mode = test::MakeCommand(kNames);
  mode.mode = 3;
  CHECK(CheckCommand(mode, kNames).find("mode") != std::string::npos);
}

TEST_CASE("CheckCommand gives equal messages for equal problems", "[sim][command]") {
  auto a = test::MakeCommand(kNames);
  auto b = test::MakeCommand(kNames, 0.7, 50.0);
  a.q_ref[1] = std::nan("");
  b.q_ref[1] = std::nan("");
  CHECK(CheckCommand(a, kNames) == CheckCommand(b, kNames));
}

}  // namespace
}  // namespace wbc::supervisor
