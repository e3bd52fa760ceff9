#pragma once
// The names a scenario may refer to in the daemon's stack file: its tasks
// and constraints with their types, and the frames of its Cartesian tasks.
// Read from the stack file's YAML alone (the format of
// controllers/config/stack_loader.h, its `extends:` chain resolved by
// controllers/config/stack_file.h): the runner drives wbcd as a black box
// over LCM and links none of the controller, so it does not build the stack;
// wbcd still validates the whole file when it starts.
//
//   tasks:        every name in `stack` (levels flattened, in order); the
//                 type is the definition's `type`
//   constraints:  the names in `constraints`, in order; the type is the
//                 definition's `type`, or for the built-ins used without a
//                 definition JointLimits (joint_limits) and
//                 JointVelocityLimits (velocity_limits)

#include <map>
#include <string>
#include <vector>

namespace wbc::scenario {

struct StackNames {
  std::string file;                      // where it was read from (messages)
  std::vector<std::string> tasks;        // stack order
  std::vector<std::string> constraints;  // the file's order (the status's)
  std::map<std::string, std::string> types;  // task or constraint -> type
  // Cartesian tasks: distal_link and base_link ("world" when absent).
  std::map<std::string, std::string> distal_link, base_link;

  bool HasTask(const std::string& name) const;
  bool HasConstraint(const std::string& name) const;
  // The type of a task or constraint, "" when unknown.
  std::string Type(const std::string& name) const;
  // The tasks (or constraints) of type `type`, in order.
  std::vector<std::string> TasksOfType(const std::string& type) const;
  std::vector<std::string> ConstraintsOfType(const std::string& type) const;
};

// Reads the names from stack-file YAML text; `file` names it in messages.
// Throws std::runtime_error "FILE: KEY: what is wrong" when the text is not
// YAML, has no `stack` list of lists of names, or names a task or
// constraint without a map definition (other than the two built-ins).
StackNames ParseStackNames(const std::string& yaml_text, const std::string& file);

// Reads a stack file; throws std::runtime_error when it cannot be read or
// is not a stack file (see ParseStackNames).
StackNames LoadStackNames(const std::string& path);

}  // namespace wbc::scenario
