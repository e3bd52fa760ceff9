#pragma once
// The rules every YAML file of the project is read by (stack files,
// scenario files; read through YamlNode, yaml_node.h): what a boolean, a
// number and an integer may look like, how a value is described in a
// message, and how a message says where it is:
//
//   FILE:LINE: KEY: WHAT      e.g. squat.yaml:7: left_wrist.lambda: expected ...
//
// KEY is the key path from the top of the file: map keys joined by '.',
// list items as [i] ("runs[0].steps[2].move.tasks[1]", "stack[1][0]").
// LINE is left out when the node has no position in the file, KEY at the
// top of the file.

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

namespace wbc::controllers {

// Anything wrong with a YAML file; the message is "FILE:LINE: KEY: WHAT".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "FILE:LINE: KEY" (line 0: none; key "": none): what a message is about.
std::string ConfigPlace(const std::string& file, int line, const std::string& key);
// The message for `what` at that place.
std::string ConfigErrorText(const std::string& file, int line, const std::string& key,
                            const std::string& what);

// The node's line in its file, 1-based; 0 when it has none (absent,
// without a value, or not read from a file).
int LineOf(const YAML::Node& node);

// "nothing", "a list", "a map" or the scalar in quotes.
std::string DescribeNode(const YAML::Node& node);

// A scalar true / True / TRUE or false / False / FALSE (YAML 1.2's core
// schema; yes, no, on and off are not booleans); nullopt otherwise.
std::optional<bool> ReadBool(const YAML::Node& node);
// A scalar that is all a finite number (strtod); nullopt otherwise.
std::optional<double> ReadNumber(const YAML::Node& node);
// A scalar that is all a decimal integer within int; nullopt otherwise.
std::optional<int> ReadInteger(const YAML::Node& node);

// The shortest text that reads back as x ("0.05", "1e-06").
std::string FormatNumber(double x);

// The numbers a key takes, and their wording in messages ("> 0").
struct NumberRange {
  double lo, hi;
  bool lo_open, hi_open;
  std::string text;  // "" for any finite number
  bool Contains(double x) const;
};
inline const NumberRange kAnyNumber{-std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::infinity(), true, true, ""};
inline const NumberRange kPositive{0.0, std::numeric_limits<double>::infinity(), true, true, "> 0"};
inline const NumberRange kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, true,
                                      ">= 0"};
inline const NumberRange kUnit{0.0, 1.0, true, false, "in (0, 1]"};
inline const NumberRange kClosedUnit{0.0, 1.0, false, false, "in [0, 1]"};
inline const NumberRange kFraction{0.0, 1.0, false, true, "in [0, 1)"};

}  // namespace wbc::controllers
