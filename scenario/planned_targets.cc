#include "scenario/planned_targets.h"

#include <sstream>
#include <stdexcept>

#include "model/robot_model.h"
#include "planner/plan_config.h"
#include "planner/plan_problem.h"
#include "planner/planner.h"

namespace wbc::scenario {
namespace {

std::vector<Step*> PlannedSteps(ScenarioConfig* c) {
  std::vector<Step*> out;
  auto add = [&](std::vector<Step>& steps) {
    for (Step& s : steps)
      if (s.planned) out.push_back(&s);
  };
  add(c->setup);
  for (RunConfig& run : c->runs) add(run.steps);
  add(c->motion);
  return out;
}

const TrackedTask* Tracked(const ScenarioConfig& c, const std::string& task) {
  for (const TrackedTask& t : c.tracked_tasks)
    if (t.task == task) return &t;
  return nullptr;
}

}  // namespace

std::string ResolvePlannedSteps(const model::RobotDescription& description, ScenarioConfig* config) {
  const std::vector<Step*> steps = PlannedSteps(config);
  if (steps.empty()) return "";
  if (config->plan.empty())
    throw std::runtime_error(Where(*config, steps.front()->key) +
                             ": a planned target needs the scenario's `plan:` (a wbc-plan file)");
  for (const Step* s : steps) {
    if (s->kind != StepKind::kMoveTo) continue;
    const TrackedTask* t = Tracked(*config, s->tasks.at(0));
    if (t == nullptr || t->base_frame != "world")
      throw std::runtime_error(Where(*config, s->key) + ": a planned move_to needs its task '" +
                               s->tasks.at(0) + "' in tracked_tasks with base world");
  }
  model::RobotModel robot(description, config->mjcf);
  planner::PlanProblem problem(&robot, planner::LoadPlanFile(config->plan, description));
  planner::Planner planner(&problem);
  const planner::PlanResult answer = planner.Solve(/*warm=*/false);
  if (!answer.met) {
    std::ostringstream why;
    why << config->file << ": plan: " << config->plan << " is " << (answer.solved ? "solved but not met" : "not solved");
    for (size_t k = 0; k < answer.levels.size(); ++k)
      why << "; level " << k + 1 << " " << answer.levels[k].status << (answer.levels[k].met ? "" : ", not met");
    throw std::runtime_error(why.str() + " (wbc-plan --config " + config->plan + " says more)");
  }
  const Eigen::VectorXd q0 = problem.start(), q1 = answer.q;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.nv());
  auto position = [&](const Eigen::VectorXd& q, int frame) {
    robot.Update(q, zero);
    return Eigen::Vector3d(robot.FramePose(frame).translation());
  };
  std::ostringstream line;
  line << "plan " << config->plan << ": solved and met in " << answer.time_ms << " ms;";
  for (Step* s : steps) {
    const double f = s->planned_fraction;
    if (s->kind == StepKind::kMoveTo) {
      const int frame = robot.FrameIndex(Tracked(*config, s->tasks.at(0))->distal_frame);
      const Eigen::Vector3d p = position(q0, frame) + f * (position(q1, frame) - position(q0, frame));
      for (int i = 0; i < 3; ++i) s->position[i] = p(i);
      line << " " << s->tasks.at(0) << " at " << f << " of the plan: (" << p.x() << ", " << p.y() << ", " << p.z()
           << ") m;";
    } else {
      s->joints.clear();
      s->values.clear();
      for (int j = 0; j < robot.num_joints(); ++j) {
        const int a = robot.qpos_address(j);
        s->joints.push_back(robot.joint_names()[j]);
        s->values.push_back(q0(a) + f * (q1(a) - q0(a)));
      }
      line << " " << s->tasks.at(0) << "'s posture at " << f << " of the plan;";
    }
  }
  return line.str();
}

}  // namespace wbc::scenario
