// Scenario YAML parsing and validation: the committed squat scenario loads,
// and bad files fail with the file, the line and the key in the message.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "model/robot_description.h"
#include "model/robot_model.h"
#include "scenario/planned_targets.h"
#include "scenario/scenario_config.h"

namespace wbc::scenario {
namespace {

std::string Src(const std::string& rel) { return std::string(WBC_SOURCE_DIR) + "/" + rel; }

const model::RobotDescription& Coman() {
  static const model::RobotDescription d =
      model::LoadRobotDescription(Src("model/coman/coman.urdf"), Src("model/coman/coman.srdf"));
  return d;
}

// The squat's stack file's names (tasks left_wrist, right_wrist Cartesian,
// postural; constraints joint_limits, velocity_limits, self_collision,
// torque_limits).
const StackNames& Squat() {
  static const StackNames s = LoadStackNames(Src("controllers/config/coman_squat.yaml"));
  return s;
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
  ValidateScenario(Coman(), LoadStackNames(c.stack), &c);
  CHECK(c.name == "squat");
  CHECK(c.sim_mode == "lockstep");
  REQUIRE(c.runs.size() == 6);
  CHECK(c.runs[0].name == "with_torque_limits");
  CHECK(c.runs[5].name == "without_torque_limits");
  // sigma = 1 and the acceleration level are runs with their own stack files.
  CHECK(c.runs[2].name == "sigma_1");
  CHECK(RunStack(c, c.runs[2]) ==
        Src("scenarios/../controllers/config/coman_squat_sigma1.yaml"));
  CHECK(RunStack(c, c.runs[0]) == c.stack);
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
  CHECK(c.checks.size() == 16);
  REQUIRE(c.comparisons.size() == 1);
  CHECK(c.comparisons[0].spec.from.mark == "down");
  CHECK(c.comparisons[0].spec.to.mark == "up.end");
  CHECK(c.plots.size() == 3);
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
    CHECK_THAT(e, Catch::StartsWith("f.yaml:14: runs[0].steps[1].move.profile: expected one of "
                                    "linear, minimum_jerk, got 'cubic'"));
  }
  SECTION("a profile on a step that is no move") {
    const std::string e = ErrorOf([] {
      ParseScenario(Minimal("{set_pose: {task: left_wrist, position: [0, 0, 1], profile: linear}}"),
                    "f.yaml");
    });
    CHECK_THAT(e, Catch::StartsWith("f.yaml:9: runs[0].steps[0].set_pose.profile: unknown key; "
                                    "the keys here are: orientation, position, task"));
  }
  SECTION("unknown top-level key") {
    const std::string e = ErrorOf([] { ParseScenario(Minimal("{wait: 1}", "colour: red\n"), "f.yaml"); });
    CHECK_THAT(e, Catch::StartsWith("f.yaml:10: colour: unknown key; the keys here are: "));
  }
  SECTION("negative duration") {
    const std::string e = ErrorOf([] { ParseScenario(Minimal("{wait: -1}"), "f.yaml"); });
    CHECK_THAT(e, Catch::StartsWith("f.yaml:9: runs[0].steps[0].wait: expected a number > 0, got -1"));
  }
  SECTION("not a number") {
    const std::string e = ErrorOf([] {
      ParseScenario(Minimal("{move: {tasks: [left_wrist], offset: [0, 0, x], duration_s: 1}}"),
                    "f.yaml");
    });
    CHECK_THAT(e, Catch::StartsWith("f.yaml:9: runs[0].steps[0].move.offset[2]: expected a number, "
                                    "got 'x'"));
  }
  SECTION("missing key") {
    const std::string e =
        ErrorOf([] { ParseScenario(Minimal("{move: {tasks: [left_wrist], duration_s: 1}}"), "f.yaml"); });
    CHECK_THAT(e, Catch::StartsWith("f.yaml:9: runs[0].steps[0].move.offset: missing"));
  }
  SECTION("unknown step kind") {
    const std::string e = ErrorOf([] { ParseScenario(Minimal("{jump: 1}"), "f.yaml"); });
    CHECK_THAT(e, Catch::Contains("unknown step kind 'jump'"));
  }
  SECTION("bad boolean") {
    const std::string e =
        ErrorOf([] { ParseScenario(Minimal("{activate: {name: c, active: maybe}}"), "f.yaml"); });
    CHECK_THAT(e, Catch::StartsWith("f.yaml:9: runs[0].steps[0].activate.active: expected true or "
                                    "false, got 'maybe'"));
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
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
    CHECK_THAT(e, Catch::Contains("runs[0].steps[0].torque_limit.joints"));
    CHECK_THAT(e, Catch::Contains("'LKnee'"));
    CHECK_THAT(e, Catch::Contains("LKneeSag"));  // the list of joints
    CHECK_THAT(e, Catch::Contains("legs"));      // the list of groups
  }
  SECTION("unknown frame") {
    ScenarioConfig c = ParseScenario(Minimal("{wait: 1}", "foot_frames: [l_sole, r_heel]\n"), "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
    CHECK_THAT(e, Catch::Contains("foot_frames[1]"));
    CHECK_THAT(e, Catch::Contains("'r_heel'"));
  }
  SECTION("a move of an untracked task") {
    ScenarioConfig c = ParseScenario(
        Minimal("{move: {tasks: [right_wrist], offset: [0, 0, 1], duration_s: 1}}"), "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
    CHECK_THAT(e, Catch::Contains("'right_wrist' is not in tracked_tasks"));
  }
  SECTION("a check on an unknown run") {
    ScenarioConfig c = ParseScenario(
        Minimal("{wait: 1}", "checks:\n  - {name: c, runs: [r2], metric: min_base_height, min: 0.3}\n"),
        "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
    CHECK_THAT(e, Catch::Contains("checks[0].runs[0]"));
    CHECK_THAT(e, Catch::Contains("unknown run 'r2'; runs are: r1"));
  }
  SECTION("a plot of an unknown column") {
    ScenarioConfig c = ParseScenario(
        Minimal("{wait: 1}", "plots:\n  - {file: a.png, solid: r1, panels: [{columns: [tau_Knee]}]}\n"),
        "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
    CHECK_THAT(e, Catch::Contains("plots[0].panels[0].columns"));
    CHECK_THAT(e, Catch::Contains("'tau_Knee'"));
  }
}

TEST_CASE("the stack file's names: tasks, constraints, types and Cartesian frames") {
  const StackNames& s = Squat();
  CHECK(s.tasks == std::vector<std::string>{"left_foot", "right_foot", "left_wrist", "right_wrist",
                                            "waist_orientation", "com_xy", "postural"});
  CHECK(s.constraints == std::vector<std::string>{"joint_limits", "velocity_limits",
                                                  "self_collision", "torque_limits"});
  CHECK(s.Type("left_wrist") == "Cartesian");
  CHECK(s.Type("postural") == "Postural");
  CHECK(s.Type("torque_limits") == "TorqueLimits");
  CHECK(s.distal_link.at("left_wrist") == "l_wrist");
  CHECK(s.base_link.at("left_wrist") == "world");
  // The built-ins need no definition.
  const StackNames b = ParseStackNames("stack: [[a]]\na: {type: Com}\n"
                                       "constraints: [joint_limits, velocity_limits]\n", "s.yaml");
  CHECK(b.Type("joint_limits") == "JointLimits");
  CHECK(b.Type("velocity_limits") == "JointVelocityLimits");
  CHECK_THROWS_WITH(ParseStackNames("stack: [[a]]\n", "s.yaml"),
                    Catch::Contains("s.yaml:1: a: used in the stack file but not defined"));
  CHECK_THROWS_WITH(ParseStackNames("solver_options: {}\n", "s.yaml"),
                    Catch::Contains("s.yaml:1: stack: expected a list of levels"));
  CHECK_THROWS_WITH(LoadStackNames("/nonexistent/stack.yaml"),
                    Catch::Contains("/nonexistent/stack.yaml: cannot read the stack file"));
}

TEST_CASE("a stack file that extends another has the names of the merged file") {
  const StackNames ipopt = LoadStackNames(Src("controllers/config/coman_squat_ipopt.yaml"));
  CHECK(ipopt.tasks == Squat().tasks);
  CHECK(ipopt.constraints == Squat().constraints);
  CHECK(ipopt.types == Squat().types);
  CHECK_THROWS_WITH(ParseStackNames("extends: /nonexistent/base.yaml\n", "s.yaml"),
                    Catch::Contains("cannot open the stack file /nonexistent/base.yaml"));
}

TEST_CASE("a run's own stack: the same names as the scenario's, never in attach mode") {
  auto scenario = [](const std::string& run_stack, const std::string& extra = "") {
    return "name: t\nstack: s.yaml\nmodel: {urdf: a, mjcf: b}\n" + extra +
           "runs:\n  - name: r\n    stack: " + run_stack + "\n    steps: [{wait: 1}]\n";
  };
  const std::string dir = Src("controllers/config/");
  SECTION("a variant with the same names is accepted and started") {
    ScenarioConfig c = ParseScenario(scenario("coman_squat_sigma1.yaml"), dir + "f.yaml");
    ValidateScenario(Coman(), Squat(), &c);
    CHECK(RunStack(c, c.runs[0]) == dir + "coman_squat_sigma1.yaml");
  }
  SECTION("a stack with other names is refused with the run's line") {
    const std::string other = std::filesystem::temp_directory_path() / "wbc_other_stack.yaml";
    std::ofstream(other) << "stack: [[left_wrist]]\n"
                            "left_wrist: {type: Cartesian, distal_link: l_wrist}\n";
    ScenarioConfig c = ParseScenario(scenario(other), dir + "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
    std::filesystem::remove(other);
    CHECK_THAT(e, Catch::StartsWith(dir + "f.yaml:6: runs[0].stack: "));
    CHECK_THAT(e, Catch::Contains("does not name the same tasks and constraints"));
  }
  SECTION("attach mode shares one daemon") {
    ScenarioConfig c =
        ParseScenario(scenario("coman_squat_sigma1.yaml", "attach: true\n"), dir + "f.yaml");
    CHECK_THAT(ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); }),
               Catch::Contains("runs[0].stack: a run's own stack needs its own wbcd"));
  }
  SECTION("a missing file") {
    ScenarioConfig c = ParseScenario(scenario("nonexistent.yaml"), dir + "f.yaml");
    CHECK_THAT(ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); }),
               Catch::Contains("runs[0].stack: " + dir + "nonexistent.yaml: cannot read"));
  }
  SECTION("runs without one use the scenario's") {
    ScenarioConfig c = ParseScenario(Minimal(), "f.yaml");
    CHECK(RunStack(c, c.runs[0]) == c.stack);
  }
}

TEST_CASE("tasks and constraints unknown to the stack file are refused with file, line and names") {
  auto refusal = [](const std::string& step, const std::string& extra = "") {
    ScenarioConfig c = ParseScenario(Minimal(step, extra), "f.yaml");
    return ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
  };
  const std::string lists =
      "tasks are: left_foot, right_foot, left_wrist, right_wrist, waist_orientation, com_xy, "
      "postural; constraints are: joint_limits, velocity_limits, self_collision, torque_limits";
  SECTION("activate") {
    const std::string e = refusal("{activate: {name: torque_limit, active: false}}");
    CHECK_THAT(e, Catch::StartsWith("f.yaml:9: runs[0].steps[0].activate.name: unknown task or "
                                    "constraint 'torque_limit' in the stack file "));
    CHECK_THAT(e, Catch::Contains(lists));
  }
  SECTION("torque_limit: unknown, and a constraint of another type") {
    std::string e = refusal("torque_limit:\n          constraint: torques\n"
                            "          joints: [legs]\n          value: 20");
    CHECK_THAT(e, Catch::StartsWith("f.yaml:10: runs[0].steps[0].torque_limit.constraint: "
                                    "unknown constraint 'torques'"));
    CHECK_THAT(e, Catch::Contains(lists));
    e = refusal("{torque_limit: {constraint: joint_limits, joints: [legs], value: 20}}");
    CHECK_THAT(e, Catch::Contains("f.yaml:9: runs[0].steps[0].torque_limit.constraint: "
                                  "'joint_limits' is a JointLimits constraint; torque_limit needs "
                                  "a TorqueLimits constraint"));
    CHECK_THAT(e, Catch::EndsWith(": torque_limits"));
  }
  SECTION("posture on a task that is not postural") {
    const std::string e = refusal("{posture: {task: left_wrist, joints: {LKneeSag: 0.1}}}");
    CHECK_THAT(e, Catch::Contains("runs[0].steps[0].posture.task: 'left_wrist' is a Cartesian "
                                  "task; posture needs a Postural task"));
    CHECK_THAT(e, Catch::EndsWith(": postural"));
  }
  SECTION("gains of a constraint") {
    const std::string e = refusal("{gains: {task: torque_limits, lambda: 0.5, weight: 1}}");
    CHECK_THAT(e, Catch::Contains("f.yaml:9: runs[0].steps[0].gains.task: unknown task "
                                  "'torque_limits'"));
    CHECK_THAT(e, Catch::Contains("(it is a constraint)"));
  }
  SECTION("a move of a task the stack does not have") {
    const std::string e = refusal("{wait: 1}\n      - move:\n          tasks: [left_wrist, "
                                  "left_hand]\n          offset: [0, 0, 1]\n          duration_s: 1");
    CHECK_THAT(e, Catch::StartsWith("f.yaml:11: runs[0].steps[1].move.tasks[1]: unknown task "
                                    "'left_hand'"));
    CHECK_THAT(e, Catch::Contains(lists));
  }
  SECTION("a move_to of a task that is not Cartesian") {
    const std::string e = refusal("{move_to: {task: com_xy, position: [0, 0, 1], duration_s: 1}}");
    CHECK_THAT(e, Catch::Contains("runs[0].steps[0].move_to.task: 'com_xy' is a Com task; "
                                  "move_to needs a Cartesian task"));
  }
  SECTION("a tracked task: unknown, and with another distal frame than the stack's") {
    ScenarioConfig c = ParseScenario(Minimal("{wait: 1}", "comparisons: []\n"), "f.yaml");
    c.tracked_tasks[0].task = "left_hand";
    std::string e = ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
    CHECK_THAT(e, Catch::StartsWith("f.yaml:5: tracked_tasks[0].task: unknown task 'left_hand'"));
    ScenarioConfig d = ParseScenario(
        "name: t\nstack: s.yaml\nmodel: {urdf: a, mjcf: b}\ntracked_tasks:\n"
        "  - task: left_wrist\n    distal: r_wrist\nruns: [{name: r, steps: [{wait: 1}]}]\n",
        "f.yaml");
    e = ErrorOf([&] { ValidateScenario(Coman(), Squat(), &d); });
    CHECK_THAT(e, Catch::StartsWith("f.yaml:6: tracked_tasks[0].distal: 'r_wrist', but the "
                                    "stack's task 'left_wrist' controls 'l_wrist'"));
  }
  SECTION("the squat scenario against another stack file") {
    ScenarioConfig c = LoadScenarioFile(Src("scenarios/squat.yaml"));
    const StackNames other = ParseStackNames(
        "stack: [[left_wrist, right_wrist]]\n"
        "left_wrist: {type: Cartesian, distal_link: l_wrist}\n"
        "right_wrist: {type: Cartesian, distal_link: r_wrist}\n", "other.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), other, &c); });
    CHECK_THAT(e, Catch::Contains("squat.yaml:"));
    CHECK_THAT(e, Catch::Contains("torque_limit.constraint: unknown constraint 'torque_limits' "
                                  "in the stack file other.yaml; tasks are: left_wrist, "
                                  "right_wrist; constraints are: "));
  }
}

TEST_CASE("window bounds: unknown marks and impossible windows are refused before the run") {
  // r1: settle (>= 0.5 s) marked s, wait 1 s marked w, an immediate activate
  // marked a, wait 0.5 s marked v. r2 has only the settle.
  const std::string runs =
      "name: t\nstack: s.yaml\nmodel: {urdf: a, mjcf: b}\n"
      "setup:\n  - {settle: {max_s: 2, min_s: 0.2}, mark: s}\n"
      "runs:\n"
      "  - name: r1\n    steps:\n"
      "      - {wait: 1, mark: w}\n"
      "      - {activate: {name: torque_limits, active: true}, mark: a}\n"
      "      - {wait: 0.5, mark: v}\n"
      "  - name: r2\n    steps: [{wait: 0.1}]\n";
  // The check is on line 15.
  auto check = [&](const std::string& window, const std::string& runs_of_check = "[r1]") {
    ScenarioConfig c = ParseScenario(runs + "checks:\n  - {name: c, runs: " + runs_of_check +
                                         ", metric: min_base_height, " + window + ", min: 0}\n",
                                     "f.yaml");
    return ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
  };
  SECTION("possible windows pass") {
    CHECK(check("from: 0, to: 1") == "(no error)");
    CHECK(check("from: w, to: w.end") == "(no error)");
    CHECK(check("from: w.end-1.5, to: w") == "(no error)");  // w lasts 1 s or more
    CHECK(check("from: v, to: end") == "(no error)");
    CHECK(check("from: s.end, to: 0.6") == "(no error)");  // s ends at 0.5 s or later
    CHECK(check("from: w, to: 1.2") == "(no error)");
    CHECK(check("from: a, to: a.end") == "(no error)");  // an instant
    CHECK(check("from: s, to: s.end", "[r1, r2]") == "(no error)");
  }
  SECTION("an unknown mark lists the run's marks") {
    const std::string e = check("from: dwn");
    CHECK_THAT(e, Catch::StartsWith("f.yaml:15: checks[0].from: mark 'dwn' is set by no step of "
                                    "run 'r1'"));
    CHECK_THAT(e, Catch::EndsWith("marks are: start, s, s.end, w, w.end, a, a.end, v, v.end, end"));
  }
  SECTION("a mark that one of the check's runs does not set") {
    const std::string e = check("to: w.end", "[r1, r2]");
    CHECK_THAT(e, Catch::StartsWith("f.yaml:15: checks[0].to: mark 'w.end' is set by no step of "
                                    "run 'r2'"));
    CHECK_THAT(e, Catch::EndsWith("marks are: start, s, s.end, end"));
    CHECK(check("to: w.end", "[r1]") == "(no error)");
  }
  SECTION("absolute times") {
    const std::string e = check("from: 2, to: 1.5");
    CHECK_THAT(e, Catch::StartsWith("f.yaml:15: checks[0].from: the window is empty in run 'r1': "
                                    "from 2 s comes after to 1.5 s"));
    CHECK_THAT(check("to: -1"), Catch::Contains("from start comes after to -1 s"));
  }
  SECTION("one mark with offsets") {
    CHECK_THAT(check("from: w+0.2, to: w+0.1"),
               Catch::Contains("from w+0.2 comes after to w+0.1 (the same mark, a later offset)"));
  }
  SECTION("marks in step order") {
    CHECK_THAT(check("from: w.end, to: w"),
               Catch::Contains("from w.end comes after to w (steps play in order: 'w.end' comes "
                               "at least 1 s after 'w')"));
    CHECK_THAT(check("from: v, to: w.end-0.1"), Catch::Contains("the window is empty"));
    CHECK_THAT(check("from: w.end-0.5, to: w"), Catch::Contains("the window is empty"));
    // Reversed marks of an immediate step: not after in time, still reversed.
    CHECK_THAT(check("from: v, to: a"), Catch::Contains("from v comes after to a"));
    CHECK_THAT(check("from: end, to: v"), Catch::Contains("'end' comes at least 0.5 s after 'v'"));
    CHECK_THAT(check("from: s.end, to: 0.3"), Catch::Contains("'s.end' comes at least 0.5 s "
                                                              "after 'start'"));
  }
  SECTION("comparisons: in both runs") {
    ScenarioConfig c = ParseScenario(
        runs + "comparisons:\n  - {name: c, metric: min_base_height, from: w, greater: r1, "
               "than: r2}\n", "f.yaml");
    const std::string e = ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); });
    CHECK_THAT(e, Catch::StartsWith("f.yaml:15: comparisons[0].from: mark 'w' is set by no step "
                                    "of run 'r2'"));
  }
}

TEST_CASE("a settle that could never complete is refused") {
  const std::string e = ErrorOf([] {
    ParseScenario(Minimal("{settle: {max_s: 0.4, min_s: 0.2}}"), "f.yaml");
  });
  CHECK_THAT(e, Catch::StartsWith("f.yaml:9: runs[0].steps[0].settle.max_s: the robot can never "
                                  "settle: min_s + window_s"));
  ScenarioConfig c = ParseScenario(Minimal("{settle: {max_s: 0.4, min_s: 0.2, window_s: 0.1}}"),
                                   "f.yaml");
  CHECK(c.runs[0].steps[0].window_s == 0.1);
  CHECK(ParseScenario(Minimal("{settle: {max_s: 1}}"), "f.yaml").runs[0].steps[0].window_s == 0.3);
}

TEST_CASE("Where: the line of a key or of the nearest enclosing key") {
  const ScenarioConfig c = ParseScenario(Minimal("{move: {tasks: [left_wrist], offset: [0, 0, -0.1], "
                                                 "duration_s: 1}}"), "f.yaml");
  CHECK(Where(c, "runs[0].steps[0].move.tasks[0]") == "f.yaml:9: runs[0].steps[0].move.tasks[0]");
  CHECK(Where(c, "runs[0].name") == "f.yaml:7: runs[0].name");
  CHECK(Where(c, "runs[0].steps[0].move.nothing[3]") == "f.yaml:9: runs[0].steps[0].move.nothing[3]");
  CHECK(Where(c, "checks[0].from") == "f.yaml: checks[0].from");
}

TEST_CASE("every metric parses with its keys and validates") {
  ScenarioConfig c = ParseScenario(
      Minimal("{wait: 1}",
              "checks:\n"
              "  - {name: a, metric: peak_abs_task_error, task: left_wrist, axis: orientation, max: 0.1}\n"
              "  - {name: b, metric: peak_abs_task_z_error, task: left_wrist, max: 0.1}\n"
              "  - {name: c, metric: torque_prediction_error, joints: [legs], statistic: p95, "
              "near_limit: 0.9, max: 1}\n"
              "  - {name: d, metric: binding_ticks, joints: [LKneeSag], rows: static, max: 0}\n"
              "  - {name: e, metric: rows_bind_at_peak, joints: [legs], binding: [LKneeSag, "
              "RKneeSag], min: 1}\n"
              "  - {name: f, metric: relaxed_ticks, max: 0}\n"
              "  - {name: g, metric: self_contacts, max: 0}\n"
              "  - {name: h, metric: min_self_distance, min: 0}\n"
              "  - {name: i, metric: peak_over_limit, joints: limited, max: 1.05}\n"
              "  - {name: j, metric: torque_faults, joints: [right_leg], max: 0}\n"
              "  - {name: k, metric: min_trajectory_rate, above: 0}\n"
              "  - {name: l, metric: trajectory_slowed_ticks, max: 100}\n"
              "  - {name: m, metric: constraint_binding_ticks, constraint: self_collision, max: 0}\n"
              "  - {name: n, metric: binding_ticks, max: 10}\n"
              "  - {name: o, metric: torque_prediction_error, joints: limited, statistic: median, max: 1}\n"),
      "f.yaml");
  ValidateScenario(Coman(), Squat(), &c);
  REQUIRE(c.checks.size() == 15);
  auto spec = [&](int i) { return c.checks[static_cast<std::size_t>(i)].spec; };
  CHECK(spec(0).metric == Metric::kPeakAbsTaskError);
  CHECK(spec(0).axis == TaskAxis::kOrientation);
  CHECK(spec(1).metric == Metric::kPeakAbsTaskError);  // the alias
  CHECK(spec(1).axis == TaskAxis::kZ);
  CHECK(spec(2).metric == Metric::kTorquePredictionError);
  CHECK(spec(2).statistic == Statistic::kP95);
  CHECK(spec(2).near_limit == 0.9);
  CHECK(spec(2).joints.size() == 12);  // legs expanded
  CHECK(spec(3).rows == RowSet::kStatic);
  CHECK(spec(4).binding == std::vector<std::string>{"LKneeSag", "RKneeSag"});
  CHECK(spec(5).joints.empty());  // any joint
  CHECK(spec(8).limited_joints);
  CHECK(spec(8).joints.empty());
  CHECK(spec(9).joints.size() == 6);
  CHECK(spec(12).constraint == "self_collision");
  CHECK(spec(13).rows == RowSet::kTorque);  // the default
  CHECK(spec(14).near_limit == 0.8);        // the default
  CHECK(spec(14).limited_joints);
}

TEST_CASE("metric keys: required, refused, and the words they take") {
  auto error = [](const std::string& check) {
    return ErrorOf([&] { ParseScenario(Minimal("{wait: 1}", "checks:\n  - " + check + "\n"), "f.yaml"); });
  };
  CHECK_THAT(error("{name: c, metric: min_base_height, joints: [legs], min: 0}"),
             Catch::Contains("f.yaml:11: checks[0].joints: metric min_base_height does not read "
                             "'joints'; it reads no key"));
  CHECK_THAT(error("{name: c, metric: peak_abs_task_z_error, task: left_wrist, axis: x, max: 1}"),
             Catch::Contains("checks[0].axis: metric peak_abs_task_z_error does not read 'axis'; "
                             "it reads: task (use metric peak_abs_task_error for another axis)"));
  CHECK_THAT(error("{name: c, metric: peak_abs_task_error, task: left_wrist, max: 1}"),
             Catch::Contains("f.yaml:11: checks[0].axis: missing"));
  CHECK_THAT(error("{name: c, metric: peak_abs_task_error, task: left_wrist, axis: w, max: 1}"),
             Catch::Contains("f.yaml:11: checks[0].axis: expected one of x, y, z, position, "
                             "orientation, got 'w'"));
  CHECK_THAT(error("{name: c, metric: torque_prediction_error, joints: [legs], max: 1}"),
             Catch::Contains("f.yaml:11: checks[0].statistic: missing"));
  CHECK_THAT(error("{name: c, metric: torque_prediction_error, joints: [legs], statistic: p99, "
                   "max: 1}"),
             Catch::Contains("f.yaml:11: checks[0].statistic: expected one of median, p95, max, "
                             "got 'p99'"));
  CHECK_THAT(error("{name: c, metric: torque_prediction_error, joints: [legs], statistic: max, "
                   "near_limit: 1.5, max: 1}"),
             Catch::Contains("f.yaml:11: checks[0].near_limit: expected a number in [0, 1], got 1.5"));
  CHECK_THAT(error("{name: c, metric: binding_ticks, rows: lower, max: 1}"),
             Catch::Contains("f.yaml:11: checks[0].rows: expected one of torque, static, relaxed, any, "
                             "got 'lower'"));
  CHECK_THAT(error("{name: c, metric: peak_over_limit, joints: [limited, legs], max: 1}"),
             Catch::Contains("checks[0].joints: 'limited' stands alone"));
  CHECK_THAT(error("{name: c, metric: rows_bind_at_peak, joints: [legs], binding: limited, min: 1}"),
             Catch::Contains("checks[0].binding: 'limited' is not a joint here"));
  CHECK_THAT(error("{name: c, metric: peak_over_limit, max: 1}"),
             Catch::Contains("f.yaml:11: checks[0].joints: missing"));
  CHECK_THAT(error("{name: c, metric: torque_limit, max: 1}"),
             Catch::Contains("unknown metric 'torque_limit'; metrics are: peak_abs_tau, "));
  // Validation: names of the stack, joints of the robot.
  ScenarioConfig c = ParseScenario(
      Minimal("{wait: 1}", "checks:\n  - {name: c, metric: constraint_binding_ticks, "
                           "constraint: torque, max: 0}\n"), "f.yaml");
  CHECK_THAT(ErrorOf([&] { ValidateScenario(Coman(), Squat(), &c); }),
             Catch::Contains("f.yaml:11: checks[0].constraint: unknown constraint 'torque' in the "
                             "stack file "));
  ScenarioConfig d = ParseScenario(
      Minimal("{wait: 1}", "checks:\n  - {name: c, metric: rows_bind_at_peak, joints: [legs], "
                           "binding: [LKnee], min: 1}\n"), "f.yaml");
  CHECK_THAT(ErrorOf([&] { ValidateScenario(Coman(), Squat(), &d); }),
             Catch::Contains("f.yaml:11: checks[0].binding: unknown joint or group 'LKnee'"));
}

TEST_CASE("plot panels: column styles and binding joints") {
  ScenarioConfig c = ParseScenario(
      Minimal("{wait: 1}",
              "plots:\n"
              "  - file: knee.png\n"
              "    solid: r1\n"
              "    panels:\n"
              "      - title: knee\n"
              "        columns: [tau_LKneeSag, {column: tau_lo_LKneeSag, with: steps},\n"
              "                  {column: tau_hi_LKneeSag, with: steps}, {column: tau_pred_LKneeSag, with: points}]\n"
              "        binding: [LKneeSag, right_leg]\n"),
      "f.yaml");
  ValidateScenario(Coman(), Squat(), &c);
  const PlotPanel& p = c.plots.at(0).panels.at(0);
  REQUIRE(p.columns.size() == 4);
  CHECK(p.columns[0].column == "tau_LKneeSag");
  CHECK(p.columns[0].style == PlotStyle::kLines);
  CHECK(p.columns[1].style == PlotStyle::kSteps);
  CHECK(p.columns[3].style == PlotStyle::kPoints);
  CHECK(p.binding.size() == 7);  // LKneeSag and the right leg's 6
  auto error = [](const std::string& panel) {
    return ErrorOf([&] {
      ScenarioConfig d = ParseScenario(
          Minimal("{wait: 1}", "plots:\n  - file: a.png\n    solid: r1\n    panels:\n      - " + panel + "\n"),
          "f.yaml");
      ValidateScenario(Coman(), Squat(), &d);
    });
  };
  CHECK_THAT(error("{columns: [{column: tau_LKneeSag, with: bars}]}"),
             Catch::Contains("f.yaml:14: plots[0].panels[0].columns[0].with: expected one of lines, "
                             "steps, points, got 'bars'"));
  CHECK_THAT(error("{columns: [tau_LKneeSag, {column: row_Knee}]}"),
             Catch::Contains("f.yaml:14: plots[0].panels[0].columns[1]: unknown CSV column 'row_Knee'"));
  CHECK_THAT(error("{columns: [tau_LKneeSag], binding: [Knee]}"),
             Catch::Contains("f.yaml:14: plots[0].panels[0].binding: unknown joint or group 'Knee'"));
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

namespace wbc::scenario {

TEST_CASE("planned steps: parsed with their fraction, either a target or planned, and need the scenario's plan") {
  ScenarioConfig c = ParseScenario(
      Minimal("{move_to: {task: left_wrist, planned: 0.5, duration_s: 1}}\n"
              "      - {posture: {task: postural, planned: 1.0}}",
              "plan: squat_plan.yaml\ndaemon: {plan: check.yaml, args: [--plan-gate]}\n"),
      "/x/dir/t.yaml");
  CHECK(c.plan == "/x/dir/squat_plan.yaml");
  CHECK(c.daemon_plan == "/x/dir/check.yaml");
  REQUIRE(c.runs[0].steps.size() == 2);
  CHECK(c.runs[0].steps[0].planned);
  CHECK(c.runs[0].steps[0].planned_fraction == 0.5);
  CHECK(c.runs[0].steps[1].planned);
  CHECK(ErrorOf([] {
          ParseScenario(Minimal("{move_to: {task: left_wrist, position: [0, 0, 1], planned: 1, duration_s: 1}}"),
                        "f.yaml");
        }).find("give either position or planned") != std::string::npos);
  CHECK(ErrorOf([] { ParseScenario(Minimal("{posture: {task: postural, planned: 0}}"), "f.yaml"); })
            .find("planned") != std::string::npos);
}

TEST_CASE("planned targets come from the plan's answer: its hands, and a fraction of the way to its waist") {
  ScenarioConfig c = ParseScenario(
      "name: t\n"
      "stack: ../controllers/config/coman_squat_planned.yaml\n"
      "plan: ../controllers/config/coman_squat_plan.yaml\n"
      "model: {urdf: ../model/coman/coman.urdf, srdf: ../model/coman/coman.srdf, mjcf: ../mjcf/coman_scene.xml}\n"
      "tracked_tasks:\n"
      "  - {task: left_wrist, distal: l_wrist}\n"
      "  - {task: waist_position, distal: Waist}\n"
      "runs:\n"
      "  - name: r1\n"
      "    steps:\n"
      "      - {move_to: {task: left_wrist, planned: 1.0, duration_s: 1}}\n"
      "      - {move_to: {task: waist_position, planned: 0.5, duration_s: 1}}\n"
      "      - {posture: {task: postural, planned: 1.0}}\n",
      Src("scenarios/t.yaml"));
  ValidateScenario(Coman(), LoadStackNames(c.stack), &c);
  const std::string line = ResolvePlannedSteps(Coman(), &c);
  CHECK(line.find("solved and met") != std::string::npos);
  const auto& steps = c.runs[0].steps;
  // The plan's hands are 0.18 m below where they are at home, as its file
  // asks; the waist half way down from home's 0.4768 m.
  model::RobotModel robot(Coman(), c.mjcf);
  robot.Update(robot.Keyframe("home"), Eigen::VectorXd::Zero(robot.nv()));
  const Eigen::Vector3d hand = robot.FramePose(robot.FrameIndex("l_wrist")).translation();
  CHECK(steps[0].position[2] == Approx(hand.z() - 0.18).margin(1e-3));
  CHECK(steps[0].position[0] == Approx(hand.x()).margin(1e-3));
  const double waist_home = robot.FramePose(robot.FrameIndex("Waist")).translation().z();
  CHECK(steps[1].position[2] < waist_home - 0.02);
  CHECK(steps[1].position[2] > waist_home - 0.1);
  CHECK(steps[2].joints.size() == static_cast<size_t>(robot.num_joints()));
  CHECK(steps[2].values.size() == steps[2].joints.size());
  // Without the plan: refused, naming the step.
  c.plan.clear();
  c.runs[0].steps[0].planned = true;
  CHECK(ErrorOf([&] { ResolvePlannedSteps(Coman(), &c); }).find("needs the scenario's `plan:`") != std::string::npos);
}

}  // namespace wbc::scenario
