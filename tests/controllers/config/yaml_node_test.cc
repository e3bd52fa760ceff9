// YamlNode, the one reader of the project's YAML files: key paths, lines,
// absent and value-less keys, unknown keys, and what each reader takes.

#include "controllers/config/yaml_node.h"

#include <catch2/catch.hpp>

namespace wbc::controllers {
namespace {

const char* const kText =
    "solver:\n"               // 1
    "  gain: 0.5\n"           // 2
    "  empty:\n"              // 3
    "stack:\n"                // 4
    "  - [a, b]\n"            // 5
    "  - [c]\n"               // 6
    "flag: yes\n";            // 7

// The message of the ConfigError f throws.
template <class F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_CASE("key paths join map keys with '.' and list items with [i]", "[config][yaml]") {
  const YamlNode top(YAML::Load(kText), "f.yaml");
  CHECK(top.Get("solver").Get("gain").path() == "solver.gain");
  CHECK(top.Get("stack").At(1).At(0).path() == "stack[1][0]");
  CHECK(top.Get("stack").At(1).At(0).String() == "c");
  CHECK(top.Get("stack").At(1).line() == 6);
  CHECK(ErrorOf([&] { top.Get("stack").At(0).At(1).Fail("not b"); }) == "f.yaml:5: stack[0][1]: not b");
  CHECK(ErrorOf([&] { top.Fail("not this file"); }) == "f.yaml:1: not this file");
}

TEST_CASE("a missing key is named with the line of its map", "[config][yaml]") {
  const YamlNode top(YAML::Load(kText), "f.yaml");
  CHECK(ErrorOf([&] { top.Get("solver").Get("lambda"); }) ==
        "f.yaml:2: solver.lambda: missing; it is required here");
  CHECK(top.Get("solver").Number("lambda", 0.25, kUnit) == 0.25);
  CHECK_FALSE(top.Child("nothing").Child("deeper").Has("deepest"));
}

TEST_CASE("a key without a value reads as absent", "[config][yaml]") {
  const YamlNode solver = YamlNode(YAML::Load(kText), "f.yaml").Get("solver");
  CHECK_FALSE(solver.Has("empty"));
  CHECK(solver.Number("empty", 3.0, kPositive) == 3.0);
  CHECK(ErrorOf([&] { solver.Get("empty"); }) == "f.yaml:2: solver.empty: missing; it is required here");
}

TEST_CASE("keys not asked for are refused, listing the known ones", "[config][yaml]") {
  const YamlNode top(YAML::Load(kText), "f.yaml");
  top.Has("solver");
  CHECK(ErrorOf([&] { top.CheckUnknown({"stack"}); }) ==
        "f.yaml:7: flag: unknown key; the keys here are: solver, stack");
  top.Has("flag");
  CHECK(ErrorOf([&] { top.CheckUnknown({"stack"}); }) == "(no error)");
  const YamlNode solver = top.Get("solver");
  CHECK(ErrorOf([&] { solver.CheckUnknown({"gain"}); }) ==
        "f.yaml:3: solver.empty: unknown key; the keys here are: gain");
  CHECK(ErrorOf([&] { top.Get("stack").Has("a"); }) == "f.yaml:5: stack: expected a map, got a list");
}

TEST_CASE("the readers say what they expected and what they got", "[config][yaml]") {
  const YamlNode top(YAML::Load(kText), "f.yaml");
  CHECK(top.Get("solver").Get("gain").Number(kFraction) == 0.5);
  CHECK(ErrorOf([&] { top.Get("solver").Number("gain", 1.0, NumberRange{1, 2, false, false, "in [1, 2]"}); }) ==
        "f.yaml:2: solver.gain: expected a number in [1, 2], got 0.5");
  CHECK(ErrorOf([&] { top.Get("flag").Bool(); }) == "f.yaml:7: flag: expected true or false, got 'yes'");
  CHECK(ErrorOf([&] { top.Get("flag").Choice({"on", "off"}); }) ==
        "f.yaml:7: flag: expected one of on, off, got 'yes'");
  CHECK(ErrorOf([&] { top.Get("solver").Get("gain").Integer(0); }) ==
        "f.yaml:2: solver.gain: expected an integer >= 0, got '0.5'");
  CHECK(ErrorOf([&] { top.Get("stack").String(); }) == "f.yaml:5: stack: expected a string, got a list");
  CHECK(ErrorOf([&] { top.Get("stack").Strings(); }) ==
        "f.yaml:5: stack[0]: expected a string, got a list");
  CHECK(top.Get("stack").At(0).Strings() == std::vector<std::string>{"a", "b"});
  CHECK(top.Get("flag").StringOrList() == std::vector<std::string>{"yes"});
  CHECK(ErrorOf([&] { top.Get("flag").Strings(); }) == "f.yaml:7: flag: expected a list of strings, got 'yes'");
}

TEST_CASE("the keys of a map carry their own place, and lines are recorded", "[config][yaml]") {
  std::map<std::string, int> lines;
  const YamlNode top(YAML::Load(kText), "f.yaml", "", &lines);
  const std::vector<YamlNode> keys = top.Keys();
  REQUIRE(keys.size() == 3);
  CHECK(keys[2].String() == "flag");
  CHECK(ErrorOf([&] { keys[1].Fail("a typo?"); }) == "f.yaml:4: stack: a typo?");
  top.Get("stack").At(1).At(0);
  CHECK(lines.at("stack[1][0]") == 6);
  CHECK(lines.count("flag") == 0);  // a key itself is not recorded
}

}  // namespace
}  // namespace wbc::controllers
