#pragma once
// The programs' shared command-line rule: an option's value follows it as
// the next argument or after '=' (--lcm-url=URL).

#include <cmath>
#include <cstdlib>
#include <stdexcept>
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

// The value `text` of `option` as a number: all of it a finite number
// (strtod) and at least `min`. Throws std::invalid_argument naming the
// option, what it expects and what it got.
inline double ParseNumber(const std::string& option, const std::string& text, double min) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    throw std::invalid_argument(option + ": expected a number, got '" + text + "'");
  if (value < min)
    throw std::invalid_argument(option + ": expected a number >= " + std::to_string(min) +
                                ", got " + text);
  return value;
}

}  // namespace wbc::model
