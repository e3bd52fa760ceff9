// Scenario YAML parsing and validation: the committed squat scenario loads,
// and bad files fail with the file, the line and the key in the message.

#include <catch2/catch.hpp>

#include <string>

#include "model/robot_description.h"
#include "scenario/scenario_config.h"

namespace wbc::scenario {
namespace {

std::string Src(const std::string& rel) { return std::string(WBC_SOURCE_DIR) + "/" + rel; }

const model::RobotDescription& Coman() {
  static const model::RobotDescription d =
      model::LoadRobotDescription(Src("model/coman/coman.urdf"), Src("model/coman/coman.srdf"));
  return d;
}

// A small valid scenario; `extra` is appended at top level, `step` is the
// single step of run r1.
std::string Minimal(const std::string& step = "{wait: 0.5}", const std::string& extra = "") {
  return "name: t\n"
         "stack: stack.yaml\n"
         "model: {urdf: a.urdf, mjcf: a.xml}\n"
         "tracked_tasks:\n"
         "  - {task: left_wrist, distal: l_wrist}\n"
         "runs:\n"
         "  - name: r1\n"
         "    steps:\n"
         "      - " + step + "\n" + extra;
}

// Runs f and returns the message of the std::runtime_error it throws.
template <class F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("the squat scenario parses and validates against COMAN") {
  ScenarioConfig c = LoadScenarioFile(Src("scenarios/squat.yaml"));
  ValidateScenario(Coman(), &c);
  CHECK(c.name == "squat");
  CHECK(c.sim_mode == "lockstep");
  REQUIRE(c.runs.size() == 2);
  CHECK(c.runs[0].name == "with_torque_limits");
  CHECK(c.runs[1].name == "without_torque_limits");
  // Paths are resolved against the scenario file's directory.
  CHECK(c.stack == Src("scenarios/../controllers/config/coman_squat.yaml"));
  CHECK(c.mjcf == Src("scenarios/../mjcf/coman_scene.xml"));
  // The group `legs` expands to the 12 leg joints.
  CHECK(c.summary_joints.size() == 12);
  const auto& limit = c.runs[0].steps[0];
  REQUIRE(limit.kind == StepKind::kTorqueLimit);
  CHECK(limit.joints.size() == 12);
  CHECK(limit.values.size() == 12);
  CHECK(limit.values[0] == 20.0);
  // The motion: down 0.18 m then back up by the same amount.
  const auto steps = RunSteps(c, c.runs[1]);
  int moves = 0;
  double total_z = 0.0;
  for (const auto& s : steps)
    if (s.kind == StepKind::kMove) {
      ++moves;
      total_z += s.offset[2];
    }
  CHECK(moves == 3);  // crouch, down, up
  CHECK(steps[1].kind == StepKind::kMove);  // the starting crouch
  CHECK(total_z == Approx(steps[1].offset[2]).margin(1e-12));  // back to the crouch
  CHECK(c.motion[0].offset[2] == Approx(-0.18));
  CHECK(c.motion[0].offset[2] + c.motion[1].offset[2] == Approx(0.0).margin(1e-12));
  CHECK(c.checks.size() == 5);
  REQUIRE(c.comparisons.size() == 1);
  CHECK(c.comparisons[0].spec.from.mark == "down.end");
  CHECK(c.comparisons[0].spec.from.offset_s == Approx(0.1));
  CHECK(c.comparisons[0].spec.to.mark == "up.end");
  CHECK(c.plots.size() == 2);
}

TEST_CASE("a minimal scenario parses with defaults") {
  ScenarioConfig c = ParseScenario(Minimal(), "/x/dir/t.yaml");
  CHECK(c.stack == "/x/dir/stack.yaml");
  CHECK(c.channel_prefix == "WBC_");
  CHECK(c.daemon_startup_s == 2.0);
  CHECK(c.sim_mode == "lockstep");
  CHECK(c.timeout_s > 0);
  CHECK(c.foot_frames == std::vector<std::string>{"l_sole", "r_sole"});
  REQUIRE(c.runs[0].steps.size() == 1);
  CHECK(c.runs[0].steps[0].kind == StepKind::kWait);
  CHECK(c.runs[0].steps[0].duration_s == 0.5);
  CHECK(c.tracked_tasks[0].base_frame == "world");
}

TEST_CASE("moves take a profile, linear by default") {
  ScenarioConfig c = ParseScenario(
      Minimal("{move: {tasks: [left_wrist], offset: [0, 0, -0.1], duration_s: 1, "
              "profile: minimum_jerk}}\n"
              "      - {move: {tasks: [left_wrist], offset: [0, 0, 0.1], duration_s: 1, "
              "profile: linear}}\n"
              "      - {move_to: {task: left_wrist, position: [0, 0, 1], duration_s: 1, "
              "profile: minimum_jerk}}\n"
              "      - {move: {tasks: [left_wrist], offset: [0, 0, 0.1], duration_s: 1}}"),
      "f.yaml");
  const auto& steps = c.runs[0].steps;
  REQUIRE(steps.size() == 4);
  CHECK(steps[0].profile == lcmtypes::TrajectoryProfile::kMinimumJerk);
  CHECK(steps[1].profile == lcmtypes::TrajectoryProfile::kLinear);
  CHECK(steps[2].kind == StepKind::kMoveTo);
  CHECK(steps[2].profile == lcmtypes::TrajectoryProfile::kMinimumJerk);
  CHECK(steps[3].profile == lcmtypes::TrajectoryProfile::kLinear);
}

TEST_CASE("errors name the file, the line and the key") {
  SECTION("unknown profile") {
    const std::string e = ErrorOf([] {
      ParseScenario(Minimal("{wait: 1}\n      - move:\n          tasks: [left_wrist]\n"
                            "          offset: [0, 0, 1]\n          duration_s: 1\n"
                            "          profile: cubic"),
                    "f.yaml");
    });
    CHECK_THAT(e, Catch::Contains("f.yaml:14"));
    CHECK_THAT(e, Catch::Contains("runs[0].steps[1].move.profile"));
    CHECK_THAT(e, Catch::Contains("unknown profile 'cubic'; profiles are: linear, minimum_jerk"));
  }
  SECTION("a profile on a step that is no move") {
    const std::string e = ErrorOf([] {
      ParseScenario(Minimal("{set_pose: {task: left_wrist, position: [0, 0, 1], profile: linear}}"),
                    "f.yaml");
    });
    CHECK_THAT(e, Catch::Contains("runs[0].steps[0].set_pose.profile"));
    CHECK_THAT(e, Catch::Contains("unknown key"));
  }
  SECTION("unknown top-level key") {
    const std::string e = ErrorOf([] { ParseScenario(Minimal("{wait: 1}", "colour: red\n"), "f.yaml"); });
    CHECK_THAT(e, Catch::Contains("f.yaml:10"));
    CHECK_THAT(e, Catch::Contains("colour"));
    CHECK_THAT(e, Catch::Contains("known keys"));
  }
  SECTION("negative duration") {
    const std::string e = ErrorOf([] { ParseScenario(Minimal("{wait: -1}"), "f.yaml"); });
    CHECK_THAT(e, Catch::Contains("f.yaml:9"));
    CHECK_THAT(e, Catch::Contains("runs[0].steps[0].wait"));
    CHECK_THAT(e, Catch::Contains("> 0"));
  }
  SECTION("not a number") {
    const std::string e = ErrorOf([] {
      ParseScenario(Minimal("{move: {tasks: [left_wrist], offset: [0, 0, x], duration_s: 1}}"),
                    "f.yaml");
    });
    CHECK_THAT(e, Catch::Contains("runs[0].steps[0].move.offset[2]"));
    CHECK_THAT(e, Catch::Contains("'x'"));
  }
  SECTION("missing key") {
    const std::string e =
        ErrorOf([] { ParseScenario(Minimal("{move: {tasks: [left_wrist], duration_s: 1}}"), "f.yaml"); });
    CHECK_THAT(e, Catch::Contains("runs[0].steps[0].move"));
    CHECK_THAT(e, Catch::Contains("missing key 'offset'"));
  }
  SECTION("unknown step kind") {
    const std::string e = ErrorOf([] { ParseScenario(Minimal("{jump: 1}"), "f.yaml"); });
    CHECK_THAT(e, Catch::Contains("unknown step kind 'jump'"));
  }
  SECTION("bad boolean") {
    const std::string e =
        ErrorOf([] { ParseScenario(Minimal("{activate: {name: c, active: maybe}}"), "f.yaml"); });
    CHECK_THAT(e, Catch::Contains("runs[0].steps[0].activate.active"));
    CHECK_THAT(e, Catch::Contains("true or false"));
  }
  SECTION("bad time reference") {
    const std::string e = ErrorOf([] {
      ParseScenario(Minimal("{wait: 1}", "checks:\n  - {name: c, metric: min_base_height, "
                                         "from: 'down+-1', min: 0.3}\n"),
                    "f.yaml");
    });
    CHECK_THAT(e, Catch::Contains("checks[0].from"));
    CHECK_THAT(e, Catch::Contains("expected a time"));
  }
  SECTION("a check needs exactly one bound") {
    const std::string e = ErrorOf([] {
      ParseScenario(Minimal("{wait: 1}", "checks:\n  - {name: c, metric: min_base_height, "
                                         "min: 0.3, max: 1}\n"),
                    "f.yaml");
    });
    CHECK_THAT(e, Catch::Contains("checks[0]"));
    CHECK_THAT(e, Catch::Contains("exactly one of max, min, above, below"));
  }
  SECTION("a mark used twice") {
    const std::string e = ErrorOf([] {
      ParseScenario(Minimal("wait: 1\n        mark: a\n      - {wait: 1, mark: a}"), "f.yaml");
    });
    CHECK_THAT(e, Catch::Contains("mark 'a' is used twice"));
  }
  SECTION("invalid YAML") {
    const std::string e = ErrorOf([] { ParseScenario("name: [unclosed\n", "f.yaml"); });
    CHECK_THAT(e, Catch::Contains("f.yaml"));
    CHECK_THAT(e, Catch::Contains("not valid YAML"));
  }
  SECTION("unreadable file") {
    const std::string e = ErrorOf([] { LoadScenarioFile("/nonexistent/s.yaml"); });
    CHECK_THAT(e, Catch::Contains("/nonexistent/s.yaml"));
  }
}

TEST_CASE("validation names unknown joints, groups, frames, runs and columns") {
  SECTION("unknown joint") {
    ScenarioConfig c = ParseScenario(
        Minimal("{torque_limit: {constraint: torque_limits, joints: [LKnee], value: 20}}"), "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), &c); });
    CHECK_THAT(e, Catch::Contains("runs[0].steps[0].torque_limit.joints"));
    CHECK_THAT(e, Catch::Contains("'LKnee'"));
    CHECK_THAT(e, Catch::Contains("LKneeSag"));  // the list of joints
    CHECK_THAT(e, Catch::Contains("legs"));      // the list of groups
  }
  SECTION("unknown frame") {
    ScenarioConfig c = ParseScenario(Minimal("{wait: 1}", "foot_frames: [l_sole, r_heel]\n"), "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), &c); });
    CHECK_THAT(e, Catch::Contains("foot_frames[1]"));
    CHECK_THAT(e, Catch::Contains("'r_heel'"));
  }
  SECTION("a move of an untracked task") {
    ScenarioConfig c = ParseScenario(
        Minimal("{move: {tasks: [right_wrist], offset: [0, 0, 1], duration_s: 1}}"), "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), &c); });
    CHECK_THAT(e, Catch::Contains("'right_wrist' is not in tracked_tasks"));
  }
  SECTION("a check on an unknown run") {
    ScenarioConfig c = ParseScenario(
        Minimal("{wait: 1}", "checks:\n  - {name: c, runs: [r2], metric: min_base_height, min: 0.3}\n"),
        "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), &c); });
    CHECK_THAT(e, Catch::Contains("checks[0].runs[0]"));
    CHECK_THAT(e, Catch::Contains("unknown run 'r2'; runs are: r1"));
  }
  SECTION("a plot of an unknown column") {
    ScenarioConfig c = ParseScenario(
        Minimal("{wait: 1}", "plots:\n  - {file: a.png, solid: r1, panels: [{columns: [tau_Knee]}]}\n"),
        "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), &c); });
    CHECK_THAT(e, Catch::Contains("plots[0].panels[0].columns"));
    CHECK_THAT(e, Catch::Contains("'tau_Knee'"));
  }
}

TEST_CASE("time references") {
  CHECK(ParseTimeRef("1.5").mark.empty());
  CHECK(ParseTimeRef("1.5").offset_s == 1.5);
  CHECK(ParseTimeRef("down").mark == "down");
  CHECK(ParseTimeRef("down").offset_s == 0.0);
  CHECK(ParseTimeRef("down.end-0.05").mark == "down.end");
  CHECK(ParseTimeRef("down.end-0.05").offset_s == Approx(-0.05));
  CHECK(ParseTimeRef("up+2").offset_s == 2.0);
  CHECK_THROWS_AS(ParseTimeRef(""), std::invalid_argument);
  CHECK_THROWS_AS(ParseTimeRef("a+"), std::invalid_argument);
  CHECK_THROWS_AS(ParseTimeRef("a+x"), std::invalid_argument);
  CHECK_THROWS_AS(ParseTimeRef("a b"), std::invalid_argument);
  CHECK(FormatTimeRef(ParseTimeRef("down.end-0.05")) == "down.end-0.05");
}

}  // namespace wbc::scenario
