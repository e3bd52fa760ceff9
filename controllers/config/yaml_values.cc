#include "controllers/config/yaml_values.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace wbc::controllers {

std::string ConfigPlace(const std::string& file, int line, const std::string& key) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  if (!key.empty()) out += ": " + key;
  return out;
}

std::string ConfigErrorText(const std::string& file, int line, const std::string& key,
                            const std::string& what) {
  return ConfigPlace(file, line, key) + ": " + what;
}

int LineOf(const YAML::Node& node) {
  // yaml-cpp marks an empty value at the token after it (the next key).
  if (!node.IsDefined() || node.IsNull()) return 0;
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

std::string DescribeNode(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "'" + node.Scalar() + "'";
}

std::optional<bool> ReadBool(const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsScalar()) return std::nullopt;
  const std::string& s = node.Scalar();
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

std::optional<double> ReadNumber(const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsScalar()) return std::nullopt;
  const std::string& s = node.Scalar();
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::optional<int> ReadInteger(const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsScalar()) return std::nullopt;
  const std::string& s = node.Scalar();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE || v < INT_MIN || v > INT_MAX) return std::nullopt;
  return static_cast<int>(v);
}

std::string FormatNumber(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

bool NumberRange::Contains(double x) const {
  return std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
}

}  // namespace wbc::controllers
