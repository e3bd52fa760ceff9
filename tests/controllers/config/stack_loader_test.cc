// The YAML stack loader: the shipped squat file builds and solves; broken
// files are refused with a message naming the file, the key and what was
// expected.

#include "controllers/config/stack_loader.h"

#include <cstdio>
#include <fstream>

#include <catch2/catch.hpp>

#include "controllers/constraints/joint_position_limits.h"
#include "controllers/constraints/joint_velocity_limits.h"
#include "controllers/constraints/torque_limits.h"
#include "controllers/tasks/cartesian_task.h"
#include "controllers/tasks/com_task.h"
#include "controllers/tasks/contact_task.h"
#include "controllers/tasks/postural_task.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

const std::string kSquat = test::SourcePath("controllers/config/coman_squat.yaml");

// Standing wrenches: half the weight on each ankle sensor, upwards in the
// world, as the wrench the foot side applies to the robot (sensor axes).
void SetStandingWrenches(TorqueLimits& limits, const model::RobotModel& robot) {
  for (const std::string& frame : limits.contact_names()) {
    const Eigen::Matrix3d R_WS = robot.FramePose(robot.FrameIndex(frame)).linear();
    const Eigen::Vector3d f_W(0, 0, 0.5 * robot.total_mass() * 9.81);
    limits.SetMeasuredWrench(frame, R_WS.transpose() * f_W, Eigen::Vector3d::Zero());
  }
}

TEST_CASE("the ipopt variant of the squat stack differs only in its back-end", "[config]") {
  auto robot = test::LoadComan();
  const LoadedStack loaded =
      LoadStack(test::SourcePath("controllers/config/coman_squat_ipopt.yaml"), *robot);
  CHECK(loaded.options.solver.back_end == "ipopt");
  const LoadedStack active_set = LoadStack(kSquat, *robot);
  CHECK(loaded.levels == active_set.levels);
  REQUIRE(loaded.command_gains.size() == active_set.command_gains.size());
  for (size_t i = 0; i < loaded.command_gains.size(); ++i) {
    CHECK(loaded.command_gains[i].joint_or_group == active_set.command_gains[i].joint_or_group);
    CHECK(loaded.command_gains[i].kp == active_set.command_gains[i].kp);
    CHECK(loaded.command_gains[i].kd == active_set.command_gains[i].kd);
  }
}

TEST_CASE("the squat stack file loads as the paper's experiment", "[config]") {
  auto robot = test::LoadComan();
  const LoadedStack loaded = LoadStack(kSquat, *robot);
  CHECK(loaded.context.dt_s == 0.001);
  CHECK(loaded.context.level == ControlLevel::kVelocity);
  CHECK(loaded.kinematic_state == KinematicState::kOpenLoop);
  CHECK(loaded.options.solver.back_end == "active-set");
  CHECK(loaded.options.regularisation == 1e-2);
  REQUIRE(loaded.stack->num_levels() == 3);
  CHECK(loaded.levels[0] == std::vector<std::string>{"left_foot", "right_foot"});
  CHECK(loaded.levels[1].size() == 4);
  CHECK(loaded.task<ContactTask>("left_foot")->contact_config().distal_link == "l_sole");
  CHECK(loaded.task<CartesianTask>("left_wrist")->config().indices == std::vector<int>{0, 1, 2});
  CHECK(loaded.task<CartesianTask>("waist_orientation")->config().indices == std::vector<int>{3, 4, 5});
  CHECK(loaded.task<ComTask>("com_xy")->config().lambda == 0.1);
  CHECK(loaded.task<ComTask>("left_wrist") == nullptr);  // wrong type
  // The postural target is the SRDF home posture.
  const PosturalTask* postural = loaded.task<PosturalTask>("postural");
  REQUIRE(postural != nullptr);
  const auto& home = robot->description().group_states.at("home");
  for (int j = 0; j < robot->num_joints(); ++j) {
    CHECK(postural->target()[j] == home.at(robot->joint_names()[j]));
  }
  CHECK(loaded.constraint_names ==
        std::vector<std::string>{"joint_limits", "velocity_limits", "self_collision", "torque_limits"});
  REQUIRE(loaded.constraint<JointVelocityLimits>("velocity_limits") != nullptr);
  CHECK(loaded.constraint<JointVelocityLimits>("velocity_limits")->vmax().maxCoeff() == 0.6);
  CHECK(loaded.constraint<JointPositionLimits>("joint_limits") != nullptr);
  const TorqueLimits* torque = loaded.constraint<TorqueLimits>("torque_limits");
  REQUIRE(torque != nullptr);
  CHECK(torque->sigma() == 0.85);
  CHECK(torque->alpha() == 0.9);
  // The defaults: the servo's torque predicted, bounds that only tighten.
  CHECK(torque->config().prediction == TorquePrediction::kServo);
  CHECK(torque->config().form == TorqueForm::kTighten);
  CHECK(torque->config().static_gain == 0.1);
  CHECK(torque->contact_names() == std::vector<std::string>{"l_leg_ft", "r_leg_ft"});
  CHECK(torque->tau_max()[robot->description().JointIndex("LKneeSag")] == 20.0);
  CHECK(torque->tau_max()[robot->description().JointIndex("LElbj")] ==
        robot->description().joints[robot->description().JointIndex("LElbj")].limits.effort);
  // The leg pitch servos are stiffer than the defaults, and run at 2 kHz.
  REQUIRE(loaded.command_gains.size() == 6);
  CHECK(loaded.command_gains[2].joint_or_group == "LKneeSag");
  CHECK(loaded.command_gains[2].kp == 2000.0);
  CHECK(loaded.command_gains[2].kd == 20.0);
  CHECK(loaded.servo.kp[robot->description().JointIndex("LKneeSag")] == 2000.0);
  CHECK(loaded.servo.kd[robot->description().JointIndex("LKneeSag")] == 20.0);
  CHECK(loaded.servo.kp[robot->description().JointIndex("LElbj")] == 1000.0);
  CHECK(loaded.servo.substeps == 2);
  CHECK(loaded.governor.enabled);
}

TEST_CASE("the servo gains are the defaults with command_gains applied in order, at servo_rate_hz",
          "[config]") {
  auto robot = test::LoadComan();
  const auto& d = robot->description();
  const std::string base = "stack:\n  - [posture]\nposture: {type: Postural}\n";
  LoadedStack loaded = LoadStackFromString(
      base + "command_gains:\n  legs: {kp: 500, kd: 5}\n  LKneeSag: {kp: 2000, kd: 40}\n"
             "servo_rate_hz: 4000\n",
      "gains.yaml", *robot);
  CHECK(loaded.servo.kp[d.JointIndex("LKneeSag")] == 2000.0);
  CHECK(loaded.servo.kd[d.JointIndex("LKneeSag")] == 40.0);
  CHECK(loaded.servo.kp[d.JointIndex("RKneeSag")] == 500.0);  // the group
  CHECK(loaded.servo.kd[d.JointIndex("RAnkSag")] == 5.0);
  CHECK(loaded.servo.kp[d.JointIndex("LElbj")] == 1000.0);     // the default, 20 per N m
  CHECK(loaded.servo.kd[d.JointIndex("LWrj1")] == Approx(0.1));  // 0.02 per N m of its 5 N m
  CHECK(loaded.servo.substeps == 4);
  CHECK_THROWS_WITH(LoadStackFromString(base + "servo_rate_hz: 1500\n", "rate.yaml", *robot),
                    Catch::Contains("servo_rate_hz: expected a whole multiple of the control rate"));
}

TEST_CASE("torque constraint and governor keys are read and refused with reasons", "[config]") {
  auto robot = test::LoadComan();
  const std::string base = "stack:\n  - [posture]\nposture: {type: Postural}\nconstraints: [torque]\n";
  const std::string torque = "torque: {type: TorqueLimits, contacts: [l_leg_ft, r_leg_ft], ";
  LoadedStack loaded = LoadStackFromString(
      base + torque + "prediction: dynamics, form: paper, sigma: 0.9, static_gain: 0, "
                      "static_margin: 0.2, measured_tolerance: 2, horizon: 0.01}\n"
                      "trajectory_governor: {enabled: false, slow_down_s: 0.1, speed_up_s: 1}\n",
      "keys.yaml", *robot);
  const auto* t = loaded.constraint<TorqueLimits>("torque");
  REQUIRE(t != nullptr);
  CHECK(t->config().prediction == TorquePrediction::kDynamics);
  CHECK(t->config().form == TorqueForm::kPaper);
  CHECK(t->config().static_gain == 0.0);
  CHECK(t->config().static_margin == 0.2);
  CHECK(t->config().measured_tolerance_Nm == 2.0);
  CHECK(t->config().horizon_s == 0.01);
  CHECK_FALSE(loaded.governor.enabled);
  CHECK(loaded.governor.slow_down_s == 0.1);
  CHECK(loaded.governor.speed_up_s == 1.0);
  const std::vector<std::pair<std::string, std::string>> refusals = {
      {torque + "form: paper}\n", "torque.form: paper (eq. 8 as printed) needs `prediction: dynamics`"},
      {torque + "horizon: 0.01}\n", "torque.horizon: applies to `prediction: dynamics` only"},
      {torque + "prediction: servos}\n", "torque.prediction: expected one of servo, dynamics, got 'servos'"},
      {torque + "static_margin: 1}\n", "torque.static_margin: expected a number in [0, 1), got 1"},
      {torque + "static_gain: 2}\n", "torque.static_gain: expected a number in [0, 1], got 2"},
      {torque + "measured_tolerance: 0}\n", "torque.measured_tolerance: expected a number > 0, got 0"},
  };
  for (const auto& [yaml, message] : refusals) {
    INFO(yaml);
    CHECK_THROWS_WITH(LoadStackFromString(base + yaml, "bad.yaml", *robot), Catch::Contains(message));
  }
  CHECK(loaded.torque_limits == t);
  CHECK_THROWS_WITH(
      LoadStackFromString(base + torque + "}\ntrajectory_governor: {slow_down: 1}\n", "bad.yaml", *robot),
      Catch::Contains("trajectory_governor.slow_down: unknown key"));
  CHECK_THROWS_WITH(
      LoadStackFromString("solver_options: {kinematic_state: closed_loop}\n" + base + torque + "}\n",
                          "bad.yaml", *robot),
      Catch::Contains("closed_loop is not supported"));
  CHECK_THROWS_WITH(
      LoadStackFromString("solver_options: {level: acceleration}\n" + base + torque +
                              "prediction: dynamics, form: paper}\n",
                          "bad.yaml", *robot),
      Catch::Contains("paper (eq. 8) is a velocity-level form"));
}

TEST_CASE("command_gains are read per joint or SRDF group, in order", "[config]") {
  auto robot = test::LoadComan();
  const std::string text = "stack: [[postural]]\npostural: {type: Postural}\n"
                           "command_gains:\n  legs: {kp: 500, kd: 5}\n  LKneeSag: {kp: 2000, kd: 40}\n";
  const LoadedStack loaded = LoadStackFromString(text, "inline.yaml", *robot);
  REQUIRE(loaded.command_gains.size() == 2);
  CHECK(loaded.command_gains[0].joint_or_group == "legs");
  CHECK(loaded.command_gains[0].kp == 500.0);
  CHECK(loaded.command_gains[1].joint_or_group == "LKneeSag");
  CHECK(loaded.command_gains[1].kd == 40.0);
  CHECK(LoadStackFromString("stack: [[postural]]\npostural: {type: Postural}\n", "inline.yaml", *robot)
            .command_gains.empty());
}

TEST_CASE("the squat stack solves at home and moves the hands down with every constraint active",
          "[config]") {
  auto robot = test::LoadComan();
  LoadedStack loaded = LoadStack(kSquat, *robot);
  Eigen::VectorXd q = robot->Keyframe("home");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot->nv());
  robot->Update(q, zero);
  TorqueLimits* torque = loaded.constraint<TorqueLimits>("torque_limits");
  SetStandingWrenches(*torque, *robot);
  for (const auto& c : loaded.stack->constraints()) CHECK(c->active());

  // At home every target is met: the solution is (close to) rest.
  const StackResult& first = loaded.stack->Solve(*robot, loaded.context);
  REQUIRE(first.status == StackStatus::kSolved);
  CHECK(first.x.cwiseAbs().maxCoeff() < 1e-6);

  // Hands 2 cm down in the world; a few open-loop ticks.
  CartesianTask* left = loaded.task<CartesianTask>("left_wrist");
  CartesianTask* right = loaded.task<CartesianTask>("right_wrist");
  const double z0 = left->pose().translation().z();
  for (CartesianTask* hand : {left, right}) {
    Eigen::Isometry3d X = hand->pose();
    X.translation().z() -= 0.02;
    hand->SetTarget(X);
  }
  int relaxed = 0;
  for (int tick = 0; tick < 30; ++tick) {
    robot->Update(q, zero);
    SetStandingWrenches(*torque, *robot);
    const StackResult& result = loaded.stack->Solve(*robot, loaded.context);
    INFO("tick " << tick << ": " << ToString(result.status));
    REQUIRE((result.status == StackStatus::kSolved || result.status == StackStatus::kRelaxed));
    REQUIRE(result.x.allFinite());
    relaxed += result.status == StackStatus::kRelaxed ? 1 : 0;
    if (result.status == StackStatus::kSolved) {
      // Every bound holds: joint speeds, torque rows.
      for (int j = 0; j < robot->num_joints(); ++j) {
        CHECK(std::abs(result.x[robot->dof_address(j)]) <= 0.6 + 1e-6);
      }
      const Eigen::VectorXd Cx = torque->C() * result.x;
      CHECK((Cx - torque->l()).minCoeff() >= -1e-6);
      CHECK((torque->u() - Cx).minCoeff() >= -1e-6);
    }
    robot->Integrate(q, result.x, loaded.context.dt_s, q);
  }
  robot->Update(q, zero);
  left->Update(*robot, loaded.context);
  CHECK(left->pose().translation().z() < z0 - 1e-3);
  WARN("squat: " << relaxed << " of 30 ticks relaxed the torque rows; hand z " << z0 << " -> "
                 << left->pose().translation().z());
}

// ---------------------------------------------------------------- errors

// A small valid file; each broken variant replaces one piece of it.
const std::string kBase = R"(solver_options: {back_end: ipopt, control_dt: 0.001, level: velocity}
stack:
  - [left_foot]
  - [left_wrist, com_xy]
constraints: [velocity_limits, torque_limits]
left_foot: {type: Contact, distal_link: l_sole}
left_wrist: {type: Cartesian, distal_link: l_wrist, base_link: world, lambda: 0.1, indices: [0, 1, 2]}
com_xy: {type: Com, indices: [0, 1], lambda: 0.1}
velocity_limits: {type: JointVelocityLimits, limit: 0.6}
torque_limits: {type: TorqueLimits, sigma: 0.85, alpha: 0.9, contacts: [l_leg_ft, r_leg_ft], limits: {legs: 20.0}}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(WBC_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST_CASE("the small base file is valid", "[config]") {
  auto robot = test::LoadComan();
  const LoadedStack loaded = LoadStack(WriteTemp("stack_loader_base.yaml", kBase), *robot);
  CHECK(loaded.stack->num_levels() == 2);
  CHECK(loaded.constraints.size() == 2);
}

struct Broken {
  const char* what;
  std::string text;
  std::vector<std::string> message;  // substrings the error must contain
};

TEST_CASE("broken stack files are refused with the file, the key and what was expected",
          "[config]") {
  auto robot = test::LoadComan();
  const std::vector<Broken> cases = {
      {"missing key", Replace(kBase, "distal_link: l_wrist, ", ""),
       {".yaml:7: left_wrist.distal_link: missing"}},
      {"wrong type", Replace(kBase, "lambda: 0.1, indices: [0, 1, 2]", "lambda: fast, indices: [0, 1, 2]"),
       {"left_wrist.lambda: expected a number in (0, 1], got 'fast'"}},
      {"lambda out of range", Replace(kBase, "lambda: 0.1, indices: [0, 1, 2]", "lambda: -2, indices: [0, 1, 2]"),
       {".yaml:7: left_wrist.lambda: expected a number in (0, 1], got -2"}},
      {"unknown task type", Replace(kBase, "type: Com,", "type: CoM,"),
       {"com_xy.type: unknown task type 'CoM'", "Cartesian, Com, Contact"}},
      {"unknown frame", Replace(kBase, "distal_link: l_wrist", "distal_link: l_hand"),
       {"left_wrist.distal_link: frame 'l_hand' not found", "l_wrist"}},
      {"unknown group in limits", Replace(kBase, "{legs: 20.0}", "{legz: 20.0}"),
       {"torque_limits.limits.legz: 'legz' is neither a joint nor an SRDF group", "groups are", "legs",
        "LKneeSag"}},
      {"unknown joint in disabled_joints",
       Replace(kBase, "indices: [0, 1], lambda: 0.1}", "indices: [0, 1], lambda: 0.1, disabled_joints: [LKnee]}"),
       {"com_xy.disabled_joints[0]: joint 'LKnee' not found", "LKneeSag"}},
      {"undefined task in the stack", Replace(kBase, "[left_wrist, com_xy]", "[left_wrist, com_xy, ghost]"),
       {".yaml:4: stack[1][2]: task 'ghost' is not defined"}},
      {"undefined constraint", Replace(kBase, "[velocity_limits, torque_limits]", "[velocity_limits, torque_limts]"),
       {".yaml:5: constraints[1]: constraint 'torque_limts' is not defined"}},
      {"two torque constraints",
       Replace(kBase, "[velocity_limits, torque_limits]", "[velocity_limits, torque_limits, more_torque]") +
           "more_torque: {type: TorqueLimits, contacts: [l_leg_ft]}\n",
       {"more_torque.type: a second TorqueLimits constraint"}},
      {"not a YAML file", "stack: [left_foot\n  - ]]: {\n", {"not a valid YAML file"}},
      {"not a stack description", "just some words\n", {"expected a stack description"}},
      {"typo in a key", Replace(kBase, "{type: Com, indices", "{type: Com, lamda: 0.1, indices"),
       {"com_xy.lamda: unknown key", "lambda"}},
      {"unused definition", kBase + "right_wrist: {type: Cartesian, distal_link: r_wrist}\n",
       {"right_wrist: defined but used neither"}},
      {"sigma out of range", Replace(kBase, "sigma: 0.85", "sigma: 1.5"),
       {"torque_limits.sigma: expected a number in (0, 1], got 1.5"}},
      {"bad level", Replace(kBase, "level: velocity", "level: torque"),
       {"solver_options.level: expected one of velocity, acceleration, got 'torque'"}},
      {"bad back-end", Replace(kBase, "back_end: ipopt", "back_end: qpOASES"),
       {"solver_options.back_end: expected one of ipopt"}},
      {"missing stack", Replace(kBase, "stack:\n  - [left_foot]\n  - [left_wrist, com_xy]\n", ""),
       {"stack: missing"}},
      {"index out of range", Replace(kBase, "indices: [0, 1], lambda", "indices: [0, 3], lambda"),
       {"com_xy.indices[1]: expected a list of strictly increasing integers in [0, 3), got '3'"}},
      {"task used twice", Replace(kBase, "[left_wrist, com_xy]", "[left_wrist, left_foot]"),
       {"stack[1][1]: 'left_foot' is already used at stack[0][0]"}},
      {"constraint type in the stack", Replace(kBase, "{type: Com,", "{type: TorqueLimits,"),
       {"unknown task type 'TorqueLimits'", "list it under `constraints`"}},
      {"a level that is not a list", Replace(kBase, "  - [left_foot]", "  - left_foot"),
       {"stack[0]: expected a non-empty list of names, got 'left_foot'"}},
      {"bad limit value", Replace(kBase, "{legs: 20.0}", "{legs: -5}"),
       {"torque_limits.limits.legs: expected a torque limit in N m > 0, got -5"}},
      {"unknown joint in command_gains", kBase + "command_gains: {LKnee: {kp: 1, kd: 1}}\n",
       {"command_gains.LKnee: 'LKnee' is neither a joint nor an SRDF group", "LKneeSag", "legs"}},
      {"negative command gain", kBase + "command_gains: {legs: {kp: -1, kd: 1}}\n",
       {"command_gains.legs.kp: expected a number >= 0, got -1"}},
      {"command gain without kd", kBase + "command_gains: {legs: {kp: 1}}\n",
       {"command_gains.legs.kd: missing"}},
      {"command_gains not a map", kBase + "command_gains: [legs]\n",
       {"command_gains: expected a map {joint or SRDF group: {kp: .., kd: ..}}"}},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string name = "stack_loader_broken_" + std::to_string(i) + ".yaml";
    const std::string path = WriteTemp(name, cases[i].text);
    INFO(cases[i].what);
    std::string message;
    try {
      LoadStack(path, *robot);
    } catch (const StackConfigError& e) {
      message = e.what();
    }
    INFO("message: " << message);
    REQUIRE(!message.empty());
    CHECK(message.find(name) != std::string::npos);  // the file
    for (const std::string& part : cases[i].message) CHECK(message.find(part) != std::string::npos);
    std::remove(path.c_str());
  }
  CHECK_THROWS_WITH(LoadStack("/nonexistent/dir/squat.yaml", *robot),
                    Catch::Contains("/nonexistent/dir/squat.yaml") && Catch::Contains("cannot open"));
}

TEST_CASE("built-in constraint names need no definition", "[config]") {
  auto robot = test::LoadComan();
  const std::string text = "stack: [[postural]]\nconstraints: [joint_limits, velocity_limits]\n"
                           "postural: {type: Postural}\n";
  const LoadedStack loaded = LoadStackFromString(text, "inline.yaml", *robot);
  CHECK(loaded.constraint<JointPositionLimits>("joint_limits") != nullptr);
  const auto* v = loaded.constraint<JointVelocityLimits>("velocity_limits");
  REQUIRE(v != nullptr);
  CHECK(v->vmax()[0] == robot->description().joints[0].limits.velocity);
  CHECK(loaded.kinematic_state == KinematicState::kOpenLoop);
}

}  // namespace
}  // namespace wbc::controllers

namespace wbc::controllers {
namespace {

TEST_CASE("a stack file extends another: its keys laid over the other's", "[config]") {
  auto robot = test::LoadComan();
  const LoadedStack ipopt = LoadStack(test::SourcePath("controllers/config/coman_squat_ipopt.yaml"), *robot);
  const LoadedStack active_set = LoadStack(test::SourcePath("controllers/config/coman_squat.yaml"), *robot);
  CHECK(ipopt.options.solver.back_end == "ipopt");
  // The rest is the base's: solver_options merged key by key, tasks and constraints whole.
  CHECK(ipopt.options.regularisation == active_set.options.regularisation);
  CHECK(ipopt.levels == active_set.levels);
  CHECK(ipopt.constraint_names == active_set.constraint_names);
  CHECK(ipopt.constraint<TorqueLimits>("torque_limits")->sigma() == 0.85);
  CHECK(ipopt.servo.kp == active_set.servo.kp);

  const std::string dir = std::string(WBC_BINARY_DIR) + "/stack_loader_test_extends";
  std::system(("mkdir -p " + dir).c_str());
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  write("base.yaml", "stack:\n  - [posture]\nposture: {type: Postural, lambda: 0.5}\n");
  const std::string derived = write("derived.yaml", "extends: base.yaml\nposture: {lambda: 0.25}\n");
  const LoadedStack d = LoadStack(derived, *robot);
  CHECK(d.task<PosturalTask>("posture")->config().lambda == 0.25);
  // Errors of the base name the base; of the merge, the derived file.
  write("broken.yaml", "stack:\n  - [posture]\nposture: {type: Postural, lambda: 7}\n");
  CHECK_THROWS_WITH(LoadStack(write("on_broken.yaml", "extends: broken.yaml\n"), *robot),
                    Catch::Contains("broken.yaml:3: posture.lambda: expected a number in (0, 1], got 7"));
  CHECK_THROWS_WITH(LoadStack(write("bad_key.yaml", "extends: base.yaml\nposture: {lambdaa: 1}\n"), *robot),
                    Catch::Contains("bad_key.yaml") && Catch::Contains("posture.lambdaa: unknown key"));
  write("a.yaml", "extends: b.yaml\n");
  write("b.yaml", "extends: a.yaml\n");
  CHECK_THROWS_WITH(LoadStack(dir + "/a.yaml", *robot), Catch::Contains("extends itself"));
  CHECK_THROWS_WITH(LoadStack(write("missing.yaml", "extends: nowhere.yaml\n"), *robot),
                    Catch::Contains("cannot open the stack file") && Catch::Contains("nowhere.yaml"));
}

}  // namespace
}  // namespace wbc::controllers
