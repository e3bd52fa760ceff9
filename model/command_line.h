#pragma once
// The programs' shared command-line rule: an option's value follows it as
// the next argument or after '=' (--lcm-url=URL).

#include <string>

namespace wbc::model {

struct CommandLineArgument {
  std::string name;   // "--lcm-url" (the whole argument when it has no '=')
  std::string value;  // what follows '=', if has_value
  bool has_value = false;
};

// "--name=value" split at its first '='; anything else as it is.
inline CommandLineArgument SplitArgument(const std::string& argument) {
  const auto eq = argument.find('=');
  if (argument.rfind("--", 0) != 0 || eq == std::string::npos) return {argument, "", false};
  return {argument.substr(0, eq), argument.substr(eq + 1), true};
}

}  // namespace wbc::model
