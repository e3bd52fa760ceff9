#pragma once
// A node of a YAML file being read, with where it is: the file, the line
// and the key path (yaml_values.h). The one reader of the project's YAML
// files (stack files, scenario files): its readers take a value by the
// rules of yaml_values.h or throw ConfigError "FILE:LINE: KEY: WHAT".
//
//   const YamlNode top(YAML::Load(text), "squat.yaml");
//   const YamlNode task = top.Get("left_wrist");           // key path left_wrist
//   const double lambda = task.Number("lambda", 1.0, kUnit);  // optional, default 1
//   task.Get("indices").At(1).Fail("...");  // squat.yaml:7: left_wrist.indices[1]: ...
//   task.CheckUnknown();                    // refuses the keys not asked for
//
// A key without a value (`lambda:`, null) reads as absent, as if it were
// not written (so a stack file that extends another can put a key back to
// its default); CheckUnknown still refuses an unknown one.
// Asking a map for a key (Has, Child, Get, the key readers) records the key
// as known to that YamlNode object (not to copies of it).

#include <map>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "controllers/config/yaml_values.h"

namespace wbc::controllers {

class YamlNode {
 public:
  // `node` of `file`, at key path `path` ("": the top of the file). When
  // `lines` is not null, every node read from this one (Child, Get, At)
  // enters its key path -> line there, for messages about a key after
  // reading.
  YamlNode(YAML::Node node, std::string file, std::string path = "",
           std::map<std::string, int>* lines = nullptr);

  const YAML::Node& yaml() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  // Its line, or for a node without one (absent, not read from a file) that
  // of the nearest enclosing node with one; 0 if none has.
  int line() const { return line_; }

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  std::size_t size() const { return node_.size(); }
  // DescribeNode: "nothing", "a list", "a map" or the scalar in quotes.
  std::string Describe() const { return DescribeNode(node_); }

  // Throws ConfigError: what is wrong here.
  [[noreturn]] void Fail(const std::string& what) const;

  // A map's keys (absent or without a value: no keys; a list or a scalar
  // fails "expected a map"). Has: `key` is there with a value. Child: the
  // value at `key`, absent or not. Get: the value, failing "KEY: missing"
  // when absent.
  bool Has(const std::string& key) const;
  YamlNode Child(const std::string& key) const;
  YamlNode Get(const std::string& key) const;
  // The keys themselves, in the file's order: for messages about a key (a
  // name that is not known); String() is the key.
  std::vector<YamlNode> Keys() const;
  // Fails at the first key neither asked for so far nor in `known`, listing
  // those.
  void CheckUnknown(const std::vector<std::string>& known = {}) const;

  // A list's item i.
  YamlNode At(std::size_t i) const;

  // This node's value, or a failure saying what was expected and what it is.
  std::string String() const;
  double Number(const NumberRange& range = kAnyNumber) const;
  int Integer(int lo) const;  // >= lo
  bool Bool() const;
  std::string Choice(const std::vector<std::string>& choices) const;
  std::vector<std::string> Strings() const;  // a list of strings
  // A list of strings, or one string as a list of one.
  std::vector<std::string> StringOrList() const;

  // The value at an optional key of a map, `fallback` when it is absent.
  std::string String(const std::string& key, const std::string& fallback) const;
  double Number(const std::string& key, double fallback, const NumberRange& range) const;
  int Integer(const std::string& key, int fallback, int lo) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) const;

 private:
  // A node read from `parent` at `path`; `lines` as parent's, or null for
  // a key itself.
  YamlNode(YAML::Node node, const YamlNode& parent, std::string path,
           std::map<std::string, int>* lines);
  // Fails "expected a map" unless this is one, absent, or without a value.
  void CheckMap() const;
  std::string ChildPath(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  int line_ = 0;
  std::map<std::string, int>* lines_ = nullptr;
  mutable std::set<std::string> known_;
};

}  // namespace wbc::controllers
