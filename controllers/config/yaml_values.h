#pragma once
// The rules every YAML file of the project is read by (stack files,
// scenario files): what a boolean, a number and an integer may look like,
// how a node is described in a message, and how a message says where it is:
//
//   FILE:LINE: KEY: WHAT      e.g. squat.yaml:7: stack[1][0] 'left_wrist': lambda: expected ...
//
// (LINE when the node has a position in the file, KEY when there is one).

#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

namespace wbc::controllers {

// The message for `what` about `key`, at `at`'s line of `file`.
std::string ConfigErrorText(const std::string& file, const YAML::Node& at, const std::string& key,
                            const std::string& what);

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

}  // namespace wbc::controllers
