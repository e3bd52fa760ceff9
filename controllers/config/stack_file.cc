#include "controllers/config/stack_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "controllers/config/yaml_values.h"
#include "model/join.h"

namespace wbc::controllers {
namespace {

YAML::Node ParseYaml(const std::string& yaml, const std::string& source) {
  try {
    return YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw StackConfigError(source + ":" + std::to_string(e.mark.line + 1) +
                           ": not a valid YAML file: " + e.msg);
  }
}

// `over` laid over `base`: a map key of `over` replaces the base's, except
// that two maps merge key by key; lists and scalars are replaced whole.
YAML::Node Merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    out[key] = out[key].IsDefined() ? Merge(out[key], kv.second) : YAML::Clone(kv.second);
  }
  return out;
}

YAML::Node Resolve(YAML::Node root, const std::string& source, const CheckBase& check_base,
                   std::vector<std::string>& chain) {
  if (!root.IsMap() || !root["extends"].IsDefined()) return root;
  const YAML::Node n = root["extends"];
  const std::string at = ConfigPlace(source, LineOf(n), "extends") + ": ";
  if (!n.IsScalar()) throw StackConfigError(at + "expected the path of the stack file it extends");
  std::string path = n.Scalar();
  const auto slash = source.find_last_of('/');
  if (!path.empty() && path[0] != '/' && slash != std::string::npos) {
    path = source.substr(0, slash + 1) + path;
  }
  if (std::find(chain.begin(), chain.end(), path) != chain.end()) {
    throw StackConfigError(at + "'" + path + "' extends itself through " + model::Join(chain, " -> "));
  }
  chain.push_back(path);
  YAML::Node base = Resolve(ParseYaml(ReadStackText(path, at), path), path, check_base, chain);
  if (check_base) check_base(base, path);
  YAML::Node own = YAML::Clone(root);
  own.remove("extends");
  return Merge(base, own);
}

}  // namespace

std::string ReadStackText(const std::string& path, const std::string& for_whom) {
  std::ifstream file(path);
  if (!file) throw StackConfigError(for_whom + "cannot open the stack file " + path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

YAML::Node ResolveStackYaml(const std::string& yaml, const std::string& source,
                            const CheckBase& check_base) {
  std::vector<std::string> chain{source};
  return Resolve(ParseYaml(yaml, source), source, check_base, chain);
}

}  // namespace wbc::controllers
