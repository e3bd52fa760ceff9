// The stack loader's SelfCollisionAvoidance: every key read and checked,
// broken definitions refused with the file, the key and what was expected.
// (A file of its own beside stack_loader_test.cc, for this constraint type.)

#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "controllers/config/stack_loader.h"
#include "controllers/constraints/self_collision_avoidance.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

const std::string kBase = R"(solver_options: {back_end: active-set, control_dt: 0.001}
stack:
  - [left_foot, right_foot]
  - [posture]
constraints: [joint_limits, self_collision]
left_foot: {type: Contact, distal_link: l_sole}
right_foot: {type: Contact, distal_link: r_sole}
posture: {type: Postural, target: home}
self_collision: {type: SelfCollisionAvoidance}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string WithDefinition(const std::string& definition) {
  return Replace(kBase, "self_collision: {type: SelfCollisionAvoidance}",
                 "self_collision: " + definition);
}

TEST_CASE("SelfCollisionAvoidance loads with its defaults and with every key",
          "[config][self_collision]") {
  auto robot = test::LoadComan();
  const LoadedStack defaults = LoadStackFromString(kBase, "base.yaml", *robot);
  const auto* sca = defaults.constraint<SelfCollisionAvoidance>("self_collision");
  REQUIRE(sca != nullptr);
  CHECK(defaults.types.at("self_collision") == "SelfCollisionAvoidance");
  const SelfCollisionAvoidance::Config d;
  CHECK(sca->config().safety_distance_m == d.safety_distance_m);
  CHECK(sca->config().detection_distance_m == d.detection_distance_m);
  CHECK(sca->config().gain == d.gain);
  CHECK(sca->config().recovery_velocity == d.recovery_velocity);
  CHECK(sca->config().max_pairs == d.max_pairs);
  CHECK(sca->C().rows() == d.max_pairs);
  CHECK(sca->geometry().num_pairs() == model::SelfCollisionGeometry(*robot).num_pairs());
  CHECK(sca->active());

  const LoadedStack full = LoadStackFromString(
      WithDefinition("{type: SelfCollisionAvoidance, d_safe: 0.002, d_detect: 0.04, gain: 0.2,\n"
                     "  recovery_velocity: 0, max_pairs: 6, active: false,\n"
                     "  pairs: [[RForearm, RThighLowLeg], [LThighLowLeg, LForearm], [l_leg_ft, r_leg_ft]],\n"
                     "  exclude: [[l_leg_ft, r_leg_ft]]}"),
      "full.yaml", *robot);
  const auto* c = full.constraint<SelfCollisionAvoidance>("self_collision");
  REQUIRE(c != nullptr);
  CHECK(c->config().safety_distance_m == 0.002);
  CHECK(c->config().detection_distance_m == 0.04);
  CHECK(c->config().gain == 0.2);
  CHECK(c->config().recovery_velocity == 0.0);
  CHECK(c->config().max_pairs == 6);
  CHECK_FALSE(c->active());
  CHECK(c->geometry().num_pairs() == 2);  // three listed, one of them excluded
  CHECK(c->geometry().FindPair("LForearm", "LThighLowLeg") >= 0);
  CHECK(c->geometry().FindPair("l_leg_ft", "r_leg_ft") < 0);

  // It solves: home is clear of every pair.
  robot->Update(robot->Keyframe("home"), Eigen::VectorXd::Zero(robot->nv()));
  CHECK(defaults.stack->Solve(*robot, defaults.context).status == StackStatus::kSolved);
}

TEST_CASE("broken SelfCollisionAvoidance definitions are refused", "[config][self_collision]") {
  auto robot = test::LoadComan();
  struct Broken {
    const char* what;
    std::string definition;
    std::vector<std::string> message;
  };
  const std::string where = "base.yaml:9: self_collision.";
  const std::vector<Broken> cases = {
      {"negative d_safe", "{type: SelfCollisionAvoidance, d_safe: -0.01}",
       {where + "d_safe: expected a number >= 0, got -0.01"}},
      {"d_detect below d_safe", "{type: SelfCollisionAvoidance, d_safe: 0.02, d_detect: 0.01}",
       {where + "d_detect: expected a number > d_safe (0.02 m), got 0.01"}},
      {"d_safe above the default d_detect", "{type: SelfCollisionAvoidance, d_safe: 0.05}",
       {where + "d_safe: expected a distance below d_detect", "set d_detect above it"}},
      {"gain zero", "{type: SelfCollisionAvoidance, gain: 0}",
       {where + "gain: expected a number in (0, 1], got 0"}},
      {"gain above one", "{type: SelfCollisionAvoidance, gain: 1.5}", {where + "gain: expected a number in (0, 1]"}},
      {"negative recovery", "{type: SelfCollisionAvoidance, recovery_velocity: -0.1}",
       {where + "recovery_velocity: expected a number >= 0"}},
      {"max_pairs zero", "{type: SelfCollisionAvoidance, max_pairs: 0}",
       {where + "max_pairs: expected an integer >= 1, got '0'"}},
      {"max_pairs fractional", "{type: SelfCollisionAvoidance, max_pairs: 2.5}",
       {where + "max_pairs: expected an integer >= 1, got '2.5'"}},
      {"pairs not a list", "{type: SelfCollisionAvoidance, pairs: RForearm}",
       {where + "pairs: expected a list of body pairs [body, body], got 'RForearm'"}},
      {"a pair of three", "{type: SelfCollisionAvoidance, pairs: [[RForearm, RThighLowLeg, Waist]]}",
       {where + "pairs[0]: expected a list of body pairs [body, body], got a list of 3"}},
      {"unknown body", "{type: SelfCollisionAvoidance, pairs: [[RForearm, RThigh]]}",
       {where + "pairs[0][1]: body 'RThigh' has no self-collision geoms", "RThighLowLeg"}},
      {"a body without geoms", "{type: SelfCollisionAvoidance, exclude: [[RFoot, LFoot]]}",
       {where + "exclude[0][0]: body 'RFoot' has no self-collision geoms", "r_leg_ft"}},
      {"a pair MuJoCo excludes", "{type: SelfCollisionAvoidance, pairs: [[RForearm, RThighUpLeg]]}",
       {where + "pairs[0]: bodies 'RForearm' and 'RThighUpLeg' are not a self-collision pair"}},
      {"typo in a key", "{type: SelfCollisionAvoidance, d_safety: 0.01}",
       {where + "d_safety: unknown key", "d_detect", "d_safe", "max_pairs"}},
      {"misspelt type", "{type: SelfCollisionAvoidence}",
       {where + "type: unknown constraint type 'SelfCollisionAvoidence'", "SelfCollisionAvoidance"}},
  };
  for (const Broken& c : cases) {
    INFO(c.what);
    try {
      LoadStackFromString(WithDefinition(c.definition), "base.yaml", *robot);
      FAIL("accepted");
    } catch (const StackConfigError& e) {
      for (const std::string& part : c.message) CHECK_THAT(e.what(), Catch::Contains(part));
    }
  }
  // In the stack it is a constraint, not a task.
  try {
    LoadStackFromString(Replace(kBase, "posture: {type: Postural, target: home}",
                                "posture: {type: SelfCollisionAvoidance}"),
                        "base.yaml", *robot);
    FAIL("accepted");
  } catch (const StackConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("SelfCollisionAvoidance is a constraint"));
  }
}

}  // namespace
}  // namespace wbc::controllers
