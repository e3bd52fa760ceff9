#include "planner/plan_config.h"

#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "controllers/config/yaml_node.h"

namespace wbc::planner {
namespace {

using controllers::ConfigError;
using controllers::YamlNode;

// Joint names and SRDF groups to joint names, each once.
std::vector<std::string> ExpandJoints(const YamlNode& node, const model::RobotDescription& robot) {
  std::vector<std::string> joints;
  const std::vector<std::string> names = node.StringOrList();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    std::vector<std::string> add;
    if (robot.groups.count(name) != 0) {
      add = robot.groups.at(name);
    } else {
      bool known = false;
      for (const auto& j : robot.joints) known = known || j.name == name;
      if (!known) node.At(i).Fail("'" + name + "' is neither a joint nor an SRDF group of the robot");
      add = {name};
    }
    for (const auto& j : add)
      if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
  }
  return joints;
}

Eigen::Vector3d Vector3(const YamlNode& node) {
  if (!node.IsSequence() || node.size() != 3) node.Fail("expected [x, y, z], got " + node.Describe());
  return {node.At(0).Number(), node.At(1).Number(), node.At(2).Number()};
}

void Interval(const YamlNode& node, double* lo, double* hi) {
  if (!node.IsSequence() || node.size() != 2) node.Fail("expected [min, max], got " + node.Describe());
  *lo = node.At(0).Number();
  *hi = node.At(1).Number();
  if (!(*lo < *hi)) node.Fail("expected min < max");
}

PlanTask ParseTask(const YamlNode& def, const std::string& name, const model::RobotDescription& robot) {
  PlanTask task;
  task.name = name;
  const std::string type = def.Get("type").Choice({"Position", "Orientation", "Lowest", "Posture"});
  task.weight = def.Number("weight", 1.0, controllers::kPositive);
  auto frame = [&] {
    const YamlNode link = def.Get("distal_link");
    const std::string f = link.String();
    bool known = false;
    for (const auto& fr : robot.frames) known = known || fr.name == f;
    if (!known) link.Fail("'" + f + "' is not a link or frame of the robot");
    return f;
  };
  if (type == "Position") {
    task.type = PlanTask::Type::kPosition;
    task.frame = frame();
    if (def.Has("target") && def.Has("offset")) def.Fail("give target or offset, not both");
    if (def.Has("target")) {
      task.has_target = true;
      task.target = Vector3(def.Get("target"));
    } else if (def.Has("offset")) {
      task.offset = Vector3(def.Get("offset"));
    }
    if (def.Has("indices")) {
      const YamlNode indices = def.Get("indices");
      task.indices.clear();
      for (std::size_t i = 0; i < indices.size(); ++i) {
        const int k = indices.At(i).Integer(0);
        if (k > 2) indices.At(i).Fail("expected 0, 1 or 2 (x, y, z)");
        task.indices.push_back(k);
      }
      if (task.indices.empty()) indices.Fail("expected at least one of 0, 1, 2");
    }
  } else if (type == "Orientation") {
    task.type = PlanTask::Type::kOrientation;
    task.frame = frame();
  } else if (type == "Lowest") {
    task.type = PlanTask::Type::kLowest;
    task.frame = frame();
  } else {
    task.type = PlanTask::Type::kPosture;
    if (def.Has("joints")) {
      task.joints = ExpandJoints(def.Get("joints"), robot);
    } else {
      for (const auto& j : robot.joints) task.joints.push_back(j.name);
    }
  }
  def.CheckUnknown();
  return task;
}

}  // namespace

PlanConfig ParsePlan(const std::string& yaml_text, const std::string& file,
                     const model::RobotDescription& robot) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
  }
  const YamlNode top(root, file);
  PlanConfig plan;
  plan.file = file;
  plan.start = top.String("start", "home");
  std::set<std::string> defined{"start", "stack", "constraints"};
  const YamlNode stack = top.Get("stack");
  if (!stack.IsSequence() || stack.size() == 0) stack.Fail("expected a list of levels (lists of task names)");
  for (std::size_t l = 0; l < stack.size(); ++l) {
    std::vector<PlanTask> level;
    const YamlNode names = stack.At(l);
    for (const std::string& name : names.StringOrList()) {
      if (!top.Has(name)) names.Fail("task '" + name + "' has no definition");
      level.push_back(ParseTask(top.Get(name), name, robot));
      defined.insert(name);
    }
    if (level.empty()) names.Fail("a level needs at least one task");
    plan.levels.push_back(std::move(level));
  }
  const std::vector<std::string> constraints = top.Child("constraints").StringOrList();
  for (const std::string& name : constraints) {
    if (!top.Has(name)) top.Get("constraints").Fail("constraint '" + name + "' has no definition");
    const YamlNode def = top.Get(name);
    defined.insert(name);
    const std::string type = def.Get("type").Choice({"Contacts", "TorqueLimits", "SelfCollision"});
    if (type == "Contacts") {
      ContactSet& c = plan.contacts;
      c.frames = def.Get("frames").StringOrList();
      for (std::size_t i = 0; i < c.frames.size(); ++i) {
        bool known = false;
        for (const auto& fr : robot.frames) known = known || fr.name == c.frames[i];
        if (!known) def.Get("frames").At(i).Fail("'" + c.frames[i] + "' is not a frame of the robot");
      }
      c.friction = def.Number("friction", 0.8, controllers::kPositive);
      c.min_normal_force = def.Number("min_normal_force", 0.0, controllers::kNonNegative);
      if (def.Has("cop_x")) Interval(def.Get("cop_x"), &c.cop_x_min, &c.cop_x_max);
      if (def.Has("cop_y")) Interval(def.Get("cop_y"), &c.cop_y_min, &c.cop_y_max);
      if (def.Has("distribution")) {
        const std::string d = def.Get("distribution").String();
        if (d != "free" && d != "minimum_norm")
          def.Get("distribution").Fail("expected free or minimum_norm, got '" + d + "'");
        c.minimum_norm = d == "minimum_norm";
      }
    } else if (type == "TorqueLimits") {
      plan.sigma = def.Number("sigma", 1.0, controllers::kUnit);
      const YamlNode limits = def.Get("limits");
      for (const YamlNode& key : limits.Keys()) {
        const double nm = limits.Get(key.String()).Number(controllers::kPositive);
        for (const auto& j : ExpandJoints(key, robot)) plan.torque_limit[j] = nm;
      }
    } else {
      plan.self_collision = true;
      plan.self_collision_margin = def.Number("margin", 0.005, controllers::kNonNegative);
    }
    def.CheckUnknown();
  }
  if (plan.contacts.frames.empty()) top.Fail("no Contacts constraint: a plan stands on its contacts");
  top.CheckUnknown(std::vector<std::string>(defined.begin(), defined.end()));
  return plan;
}

PlanConfig LoadPlanFile(const std::string& path, const model::RobotDescription& robot) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot read the plan file");
  std::stringstream text;
  text << in.rdbuf();
  return ParsePlan(text.str(), path, robot);
}

}  // namespace wbc::planner
