// wbc-plan: solves a plan file (planner/plan_config.h) and prints the
// answer. See wbc-plan --help.

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "controllers/config/yaml_values.h"
#include "model/command_line.h"
#include "model/data_path.h"
#include "model/robot_description.h"
#include "model/robot_model.h"
#include "planner/plan_config.h"
#include "planner/plan_report.h"
#include "planner/planner.h"

namespace {

using namespace wbc::planner;

std::string Usage() {
  return R"(usage: wbc-plan --config PLAN.yaml [options]

Solves the plan's priority levels as nonlinear programs through Ipopt (the
configuration with its floating base, and the contact wrenches): level 1 the
hard rows (the contacts at their start poses, static balance, the static
joint torques S (g(q) - sum J_c^T w) within sigma times the limits, friction
cones, centres of pressure, self-collision margins, joint limits), then each
level's tasks with the levels above kept within a tolerance. Prints per
level the status, objective, leakage (how much of a higher level's optimum a
lower one took) and cost, the configuration, the static torques, the
wrenches, and the torque bounds that bind with their sensitivities.

--json prints instead one JSON object: solved, time_ms, max_hard_violation,
met, joint_names, q (per joint, rad), base_position (m), base_orientation (w x y
z), tau (N m per joint), binding (each {joint, tau, bound, sensitivity: per
level d objective / d limit, per N m}), levels (each {tasks, status, met,
max_residual, objective, leakage, tolerance, iterations, time_ms}), wrenches (each
{frame, force, torque}: what the environment applies to the robot, world
axes, about the origin of that frame).

A level is met when each row of its Position and Orientation tasks is
within 1 mm (1 mrad) of its target at the answer: a level that is solved
but not met asks for what the robot cannot statically do within its limits
(e.g. a squat deeper than the torque limits allow).

Exit status: 0 every level solved and met; 1 a level was not solved (the
answer printed is the last level's that was) or not met; 2 bad usage or an
unreadable or invalid file.

options:
  --config FILE        the plan (e.g. <data>/controllers/config/coman_squat_plan.yaml)
  --json               the answer as JSON on stdout
  --limit J=NM         the torque limit of joint or SRDF group J instead of
                       the plan's (repeatable), e.g. --limit legs=30
  --repeat N           solve N times, the first cold, the others warm from
                       the previous answer, and print each one's time
  --sweep J=A,B,...    solve once per limit of joint or group J, in this
                       order, each warm from the previous answer, and print
                       a line per limit (solved, each level's objective,
                       the binding joints); the answer printed is the last
  --derivative-test FILE
                       run Ipopt's derivative checker at the first level's
                       start; its report goes to FILE
  --urdf, --srdf, --mjcf FILE
                       the robot (default the project's COMAN: its URDF,
                       SRDF and mjcf/coman_scene.xml, whose keyframe the
                       plan's `start` names)
  --help               this text

)" + wbc::model::DataDirectoryLine();
}

struct Options {
  bool help = false, json = false;
  std::string config, derivative_test;
  std::vector<std::pair<std::string, double>> limits;
  int repeat = 1;
  std::string sweep_joints;
  std::vector<double> sweep_limits;
  std::string urdf = wbc::model::DataPath("model/coman/coman.urdf");
  std::string srdf = wbc::model::DataPath("model/coman/coman.srdf");
  std::string mjcf = wbc::model::DataPath("mjcf/coman_scene.xml");
};

Options Parse(const std::vector<std::string>& args) {
  Options o;
  for (wbc::model::ArgumentCursor a(args); a.Next();) {
    const std::string& n = a.name();
    if (n == "--help" || n == "-h") {
      a.NoValue();
      o.help = true;
    } else if (n == "--config") {
      o.config = a.Value();
    } else if (n == "--json") {
      a.NoValue();
      o.json = true;
    } else if (n == "--limit") {
      const std::string v = a.Value();
      const auto eq = v.find('=');
      char* end = nullptr;
      const double nm = eq == std::string::npos ? 0.0 : std::strtod(v.c_str() + eq + 1, &end);
      if (eq == std::string::npos || end == v.c_str() + eq + 1 || *end != '\0' || !(nm > 0.0))
        throw wbc::model::UsageError("--limit: expected JOINT_OR_GROUP=NM with NM > 0, got '" + v + "'");
      o.limits.emplace_back(v.substr(0, eq), nm);
    } else if (n == "--repeat") {
      const double r = a.Number(1, true);
      if (r != static_cast<int>(r)) throw wbc::model::UsageError("--repeat: expected a whole number");
      o.repeat = static_cast<int>(r);
    } else if (n == "--sweep") {
      const std::string v = a.Value();
      const auto eq = v.find('=');
      if (eq == std::string::npos) throw wbc::model::UsageError("--sweep: expected J=A,B,..., got '" + v + "'");
      o.sweep_joints = v.substr(0, eq);
      std::stringstream list(v.substr(eq + 1));
      for (std::string item; std::getline(list, item, ',');) {
        char* end = nullptr;
        const double nm = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !(nm > 0.0))
          throw wbc::model::UsageError("--sweep: expected limits > 0 N m, got '" + item + "'");
        o.sweep_limits.push_back(nm);
      }
      if (o.sweep_limits.empty()) throw wbc::model::UsageError("--sweep: no limit given");
    } else if (n == "--derivative-test") {
      o.derivative_test = a.Value();
    } else if (n == "--urdf") {
      o.urdf = a.Value();
    } else if (n == "--srdf") {
      o.srdf = a.Value();
    } else if (n == "--mjcf") {
      o.mjcf = a.Value();
    } else {
      a.Unknown();
    }
  }
  if (!o.help && o.config.empty()) throw wbc::model::UsageError("--config PLAN.yaml is required");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = Parse(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const wbc::model::UsageError& e) {
    std::cerr << "wbc-plan: " << e.what() << "\n\n" << Usage();
    return 2;
  }
  if (o.help) {
    std::cout << Usage();
    return 0;
  }
  std::unique_ptr<wbc::model::RobotModel> robot;
  std::unique_ptr<PlanProblem> problem;
  try {
    wbc::model::RobotDescription description = wbc::model::LoadRobotDescription(o.urdf, o.srdf);
    PlanConfig plan = LoadPlanFile(o.config, description);
    for (const auto& [name, nm] : o.limits) {
      std::vector<std::string> joints;
      if (description.groups.count(name) != 0) joints = description.groups.at(name);
      else joints = {description.joints.at(description.JointIndex(name)).name};
      for (const auto& j : joints) plan.torque_limit[j] = nm;
    }
    robot = std::make_unique<wbc::model::RobotModel>(std::move(description), o.mjcf);
    problem = std::make_unique<PlanProblem>(robot.get(), std::move(plan));
  } catch (const std::exception& e) {
    std::cerr << "wbc-plan: " << e.what() << "\n";
    return 2;
  }
  PlannerOptions options;
  if (!o.derivative_test.empty()) {
    options.derivative_test = "first-order";
    options.derivative_test_file = o.derivative_test;
  }
  Planner planner(problem.get(), options);
  PlanResult result;
  if (!o.sweep_limits.empty()) {
    std::vector<int> joints;
    try {
      const auto& d = robot->description();
      for (const auto& name : d.groups.count(o.sweep_joints) ? d.groups.at(o.sweep_joints)
                                                              : std::vector<std::string>{o.sweep_joints})
        joints.push_back(d.JointIndex(name));
      for (int j : joints) problem->SetTorqueLimit(j, o.sweep_limits.front());
    } catch (const std::exception& e) {
      std::cerr << "wbc-plan: --sweep: " << e.what() << "\n";
      return 2;
    }
    bool all = true;
    for (double nm : o.sweep_limits) {
      for (int j : joints) problem->SetTorqueLimit(j, nm);
      result = planner.Solve(/*warm=*/true);
      all = all && result.solved;
      std::fprintf(stderr, "wbc-plan: %s at %g N m: %s, objectives", o.sweep_joints.c_str(), nm,
                   result.solved ? "solved" : "NOT solved");
      for (const LevelResult& l : result.levels) std::fprintf(stderr, " %.6g", l.final_objective);
      std::fprintf(stderr, ", binding");
      const std::vector<Binding> binding = BindingJoints(*problem, result);
      if (binding.empty()) std::fprintf(stderr, " none");
      for (const Binding& b : binding) std::fprintf(stderr, " %s", robot->joint_names()[b.joint].c_str());
      std::fprintf(stderr, ", %.1f ms\n", result.time_ms);
    }
    if (o.json) WriteJson(*problem, result, std::cout);
    else WriteText(*problem, result, std::cout);
    return all && result.met ? 0 : 1;
  }
  for (int i = 0; i < o.repeat; ++i) {
    result = planner.Solve(/*warm=*/true);
    if (o.repeat > 1) {
      std::fprintf(stderr, "wbc-plan: solve %d (%s): %.1f ms, iterations", i + 1, i == 0 ? "cold" : "warm",
                   result.time_ms);
      for (const LevelResult& l : result.levels) std::fprintf(stderr, " %d", l.iterations);
      std::fprintf(stderr, "\n");
    }
  }
  if (o.json) WriteJson(*problem, result, std::cout);
  else WriteText(*problem, result, std::cout);
  return result.met ? 0 : 1;
}
