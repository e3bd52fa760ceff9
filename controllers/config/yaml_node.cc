#include "controllers/config/yaml_node.h"

#include <algorithm>
#include <utility>

#include "model/join.h"

namespace wbc::controllers {
namespace {

// What an absent key or item is read as: an undefined node of its own
// (yaml-cpp's stand-in for a missing map key cannot be asked anything, not
// even its type, nor be assigned to).
YAML::Node Absent() { return YAML::Node(YAML::NodeType::Undefined); }

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path,
                   std::map<std::string, int>* lines)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      line_(LineOf(node_)),
      lines_(lines) {}

YamlNode::YamlNode(YAML::Node node, const YamlNode& parent, std::string path,
                   std::map<std::string, int>* lines)
    : node_(std::move(node)), file_(parent.file_), path_(std::move(path)), lines_(lines) {
  const int own = LineOf(node_);
  line_ = own > 0 ? own : parent.line_;
  if (lines_ && own > 0) (*lines_)[path_] = own;
}

void YamlNode::Fail(const std::string& what) const {
  throw ConfigError(ConfigErrorText(file_, line_, path_, what));
}

void YamlNode::CheckMap() const {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) Fail("expected a map, got " + Describe());
}

std::string YamlNode::ChildPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool YamlNode::Has(const std::string& key) const {
  CheckMap();
  known_.insert(key);
  if (!node_.IsMap()) return false;
  const YAML::Node child = node_[key];
  return child.IsDefined() && !child.IsNull();
}

YamlNode YamlNode::Child(const std::string& key) const {
  CheckMap();
  known_.insert(key);
  const YAML::Node child = node_.IsMap() ? node_[key] : Absent();
  return YamlNode(child.IsDefined() ? child : Absent(), *this, ChildPath(key), lines_);
}

YamlNode YamlNode::Get(const std::string& key) const {
  YamlNode child = Child(key);
  if (!Has(key)) child.Fail("missing; it is required here");
  return child;
}

std::vector<YamlNode> YamlNode::Keys() const {
  CheckMap();
  std::vector<YamlNode> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(YamlNode(kv.first, *this, ChildPath(kv.first.Scalar()), nullptr));
  return out;
}

void YamlNode::CheckUnknown(const std::vector<std::string>& known) const {
  std::set<std::string> all = known_;
  all.insert(known.begin(), known.end());
  for (const YamlNode& key : Keys()) {
    if (!all.count(key.yaml().Scalar())) {
      key.Fail("unknown key; the keys here are: " +
               model::Join(std::vector<std::string>(all.begin(), all.end())));
    }
  }
}

YamlNode YamlNode::At(std::size_t i) const {
  const YAML::Node item = node_.IsSequence() && i < node_.size() ? node_[i] : Absent();
  return YamlNode(item, *this, path_ + "[" + std::to_string(i) + "]", lines_);
}

std::string YamlNode::String() const {
  if (!IsScalar()) Fail("expected a string, got " + Describe());
  return node_.Scalar();
}

double YamlNode::Number(const NumberRange& range) const {
  const std::optional<double> x = ReadNumber(node_);
  if (!x || !range.Contains(*x)) {
    Fail("expected a number" + (range.text.empty() ? "" : " " + range.text) + ", got " +
         (x ? FormatNumber(*x) : Describe()));
  }
  return *x;
}

int YamlNode::Integer(int lo) const {
  const std::optional<int> i = ReadInteger(node_);
  if (!i || *i < lo) Fail("expected an integer >= " + std::to_string(lo) + ", got " + Describe());
  return *i;
}

bool YamlNode::Bool() const {
  const std::optional<bool> b = ReadBool(node_);
  if (!b) Fail("expected true or false, got " + Describe());
  return *b;
}

std::string YamlNode::Choice(const std::vector<std::string>& choices) const {
  const std::string s = String();
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    Fail("expected one of " + model::Join(choices) + ", got '" + s + "'");
  }
  return s;
}

std::vector<std::string> YamlNode::Strings() const {
  if (!IsSequence()) Fail("expected a list of strings, got " + Describe());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(At(i).String());
  return out;
}

std::vector<std::string> YamlNode::StringOrList() const {
  return IsScalar() ? std::vector<std::string>{String()} : Strings();
}

std::string YamlNode::String(const std::string& key, const std::string& fallback) const {
  return Has(key) ? Get(key).String() : fallback;
}

double YamlNode::Number(const std::string& key, double fallback, const NumberRange& range) const {
  return Has(key) ? Get(key).Number(range) : fallback;
}

int YamlNode::Integer(const std::string& key, int fallback, int lo) const {
  return Has(key) ? Get(key).Integer(lo) : fallback;
}

bool YamlNode::Bool(const std::string& key, bool fallback) const {
  return Has(key) ? Get(key).Bool() : fallback;
}

std::string YamlNode::Choice(const std::string& key, const std::string& fallback,
                             const std::vector<std::string>& choices) const {
  return Has(key) ? Get(key).Choice(choices) : fallback;
}

}  // namespace wbc::controllers
