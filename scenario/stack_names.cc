#include "scenario/stack_names.h"

#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "controllers/config/stack_file.h"

namespace wbc::scenario {
namespace {

[[noreturn]] void Fail(const std::string& file, const YAML::Node& node, const std::string& key,
                       const std::string& what) {
  std::ostringstream out;
  out << file;
  if (node && node.Mark().line >= 0) out << ":" << node.Mark().line + 1;
  out << ": " << key << ": " << what;
  throw std::runtime_error(out.str());
}

std::string Scalar(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) Fail(file, node, key, "expected a name");
  return node.as<std::string>();
}

std::string Find(const std::map<std::string, std::string>& m, const std::string& k) {
  const auto it = m.find(k);
  return it == m.end() ? "" : it->second;
}

}  // namespace

bool StackNames::HasTask(const std::string& name) const {
  for (const auto& t : tasks)
    if (t == name) return true;
  return false;
}

bool StackNames::HasConstraint(const std::string& name) const {
  for (const auto& c : constraints)
    if (c == name) return true;
  return false;
}

std::string StackNames::Type(const std::string& name) const { return Find(types, name); }

std::vector<std::string> StackNames::TasksOfType(const std::string& type) const {
  std::vector<std::string> out;
  for (const auto& t : tasks)
    if (Type(t) == type) out.push_back(t);
  return out;
}

std::vector<std::string> StackNames::ConstraintsOfType(const std::string& type) const {
  std::vector<std::string> out;
  for (const auto& c : constraints)
    if (Type(c) == type) out.push_back(c);
  return out;
}

StackNames ParseStackNames(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = controllers::ResolveStackYaml(yaml_text, file);
  } catch (const controllers::StackConfigError& e) {
    throw std::runtime_error(e.what());
  }
  if (!root.IsMap()) Fail(file, root, "(top level)", "expected a stack file (a map with `stack`)");
  StackNames names;
  names.file = file;
  const YAML::Node stack = root["stack"];
  if (!stack || !stack.IsSequence())
    Fail(file, root, "stack", "expected a list of levels, each a list of task names");
  for (std::size_t l = 0; l < stack.size(); ++l) {
    const std::string key = "stack[" + std::to_string(l) + "]";
    if (!stack[l].IsSequence()) Fail(file, stack[l], key, "expected a list of task names");
    for (std::size_t i = 0; i < stack[l].size(); ++i)
      names.tasks.push_back(Scalar(file, stack[l][i], key + "[" + std::to_string(i) + "]"));
  }
  if (const YAML::Node c = root["constraints"]) {
    if (!c.IsSequence()) Fail(file, c, "constraints", "expected a list of constraint names");
    for (std::size_t i = 0; i < c.size(); ++i)
      names.constraints.push_back(Scalar(file, c[i], "constraints[" + std::to_string(i) + "]"));
  }
  auto define = [&](const std::string& name, bool constraint) {
    const YAML::Node d = root[name];
    if (!d) {
      if (constraint && name == "joint_limits") names.types[name] = "JointLimits";
      else if (constraint && name == "velocity_limits") names.types[name] = "JointVelocityLimits";
      else Fail(file, root, name, "used in the stack file but not defined in it");
      return;
    }
    if (!d.IsMap()) Fail(file, d, name, "expected a map with a type");
    if (d["type"] && d["type"].IsScalar()) names.types[name] = d["type"].as<std::string>();
    if (names.types[name] == "Cartesian") {
      if (d["distal_link"] && d["distal_link"].IsScalar())
        names.distal_link[name] = d["distal_link"].as<std::string>();
      names.base_link[name] = d["base_link"] && d["base_link"].IsScalar()
                                  ? d["base_link"].as<std::string>()
                                  : "world";
    }
  };
  for (const auto& t : names.tasks) define(t, false);
  for (const auto& c : names.constraints) define(c, true);
  return names;
}

StackNames LoadStackNames(const std::string& path) {
  std::string text;
  try {
    text = controllers::ReadStackText(path);
  } catch (const controllers::StackConfigError&) {
    throw std::runtime_error(path + ": cannot read the stack file (the scenario's `stack`, or "
                             "--stack); check the path");
  }
  return ParseStackNames(text, path);
}

}  // namespace wbc::scenario
