// The value rules shared by the stack loader and the scenario parser.

#include "controllers/config/yaml_values.h"

#include <catch2/catch.hpp>

namespace wbc::controllers {
namespace {

YAML::Node Scalar(const std::string& text) { return YAML::Load("v: " + text)["v"]; }

TEST_CASE("booleans are YAML 1.2's true and false only", "[config][yaml]") {
  for (const char* t : {"true", "True", "TRUE"}) CHECK(ReadBool(Scalar(t)) == true);
  for (const char* f : {"false", "False", "FALSE"}) CHECK(ReadBool(Scalar(f)) == false);
  for (const char* other : {"yes", "no", "on", "off", "1", "0", "y", "[true]"}) {
    INFO(other);
    CHECK_FALSE(ReadBool(Scalar(other)).has_value());
  }
}

TEST_CASE("numbers are finite and whole, integers decimal and within int", "[config][yaml]") {
  CHECK(ReadNumber(Scalar("0.05")) == 0.05);
  CHECK(ReadNumber(Scalar("-1e-3")) == -1e-3);
  for (const char* bad : {"fast", "1.5x", ".inf", "nan", "''", "[1]"}) {
    INFO(bad);
    CHECK_FALSE(ReadNumber(Scalar(bad)).has_value());
  }
  CHECK(kPositive.Contains(1e-9));
  CHECK_FALSE(kPositive.Contains(0.0));
  CHECK(kUnit.Contains(1.0));
  CHECK_FALSE(kFraction.Contains(1.0));
  CHECK(kAnyNumber.Contains(-1e300));
  CHECK(ReadInteger(Scalar("8")) == 8);
  CHECK(ReadInteger(Scalar("-3")) == -3);
  for (const char* bad : {"2.5", "1e3", "99999999999", "x"}) {
    INFO(bad);
    CHECK_FALSE(ReadInteger(Scalar(bad)).has_value());
  }
}

TEST_CASE("messages say file:line: key: what", "[config][yaml]") {
  const YAML::Node root = YAML::Load("a: 1\nb:\n  c: oops\n");
  CHECK(LineOf(root["b"]["c"]) == 3);
  CHECK(LineOf(root["missing"]) == 0);
  CHECK(ConfigErrorText("f.yaml", 3, "b.c", "expected a number") ==
        "f.yaml:3: b.c: expected a number");
  CHECK(ConfigErrorText("f.yaml", 0, "", "empty") == "f.yaml: empty");
  CHECK(ConfigPlace("f.yaml", 0, "b.c") == "f.yaml: b.c");
  CHECK(DescribeNode(root["b"]) == "a map");
  CHECK(DescribeNode(root["b"]["c"]) == "'oops'");
  CHECK(DescribeNode(root["missing"]) == "nothing");
}

}  // namespace
}  // namespace wbc::controllers
