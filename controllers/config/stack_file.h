#pragma once
// A stack file's YAML with its `extends:` chain resolved: `extends:
// other.yaml` (relative to the file) lays the file's keys over the other's,
// two maps merging key by key, anything else replaced whole. Shared by the
// stack loader and by tools that only read names from a stack file (the
// scenario runner), so both see the same merged description.

#include <functional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "controllers/config/yaml_values.h"

namespace wbc::controllers {

// What is wrong with a stack file ("FILE:LINE: KEY: WHAT", yaml_values.h).
using StackConfigError = ConfigError;

// Called on each base file's resolved description before it is merged, so
// a base is checked on its own and its own errors name its file.
using CheckBase = std::function<void(const YAML::Node& base, const std::string& path)>;

// Parses `yaml` (named `source` in messages) and resolves its extends chain.
// Throws StackConfigError: not YAML (with the line), an unreadable base, a
// cycle (naming the chain), an `extends` that is not a path.
YAML::Node ResolveStackYaml(const std::string& yaml, const std::string& source,
                            const CheckBase& check_base = {});

// The text of a stack file; `for_whom` prefixes the message when it cannot
// be opened.
std::string ReadStackText(const std::string& path, const std::string& for_whom = "");

}  // namespace wbc::controllers
