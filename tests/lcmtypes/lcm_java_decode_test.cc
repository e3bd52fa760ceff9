// The Java classes in wbc_lcmtypes.jar (what lcm-spy decodes with) read what
// the C++ headers write: C++ encodes a robot_state_t to a file, a small Java
// program decodes it and prints every field, and the values must be equal.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "lcmtypes/lcm_codec.h"
#include "tests/lcmtypes/test_messages.h"

namespace {

using namespace wbc::lcmtypes::test;

// Runs `command`, returns its standard output; *exit_status gets its status.
std::string RunAndCapture(const std::string& command, int* exit_status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char chunk[4096];
  size_t n = 0;
  while ((n = fread(chunk, 1, sizeof chunk, pipe)) > 0) out.append(chunk, n);
  const int status = pclose(pipe);
  *exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// "<field> <index> <value>" lines -> map keyed by "field index".
std::map<std::string, std::string> ParseFields(const std::string& text) {
  std::map<std::string, std::string> fields;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string field, index, value;
    words >> field >> index;
    std::getline(words >> std::ws, value);
    fields[field + " " + index] = value;
  }
  return fields;
}

class Printed {
 public:
  explicit Printed(std::map<std::string, std::string> fields) : fields_(std::move(fields)) {}

  std::string Text(const std::string& field, int index) const {
    const auto it = fields_.find(field + " " + std::to_string(index));
    INFO("field " << field << "[" << index << "]");
    REQUIRE(it != fields_.end());
    return it->second;
  }
  double Double(const std::string& field, int index) const {
    const std::string text = Text(field, index);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    INFO("field " << field << "[" << index << "] = '" << text << "'");
    REQUIRE(end == text.c_str() + text.size());
    return value;
  }
  long long Integer(const std::string& field, int index) const {
    return std::stoll(Text(field, index));
  }

 private:
  std::map<std::string, std::string> fields_;
};

}  // namespace

TEST_CASE("Java decodes what C++ encodes (robot_state_t)", "[lcmtypes][java]") {
  const wbc::robot_state_t state = MakeRobotState();
  std::vector<uint8_t> buffer;
  REQUIRE(wbc::lcmtypes::EncodeMessage(state, &buffer) > 0);

  const std::string path = std::string(WBC_BINARY_DIR) + "/tests/lcmtypes/robot_state_" +
                           std::to_string(getpid()) + ".bin";
  {
    std::ofstream file(path, std::ios::binary);
    file.write(reinterpret_cast<const char*>(buffer.data()),
               static_cast<std::streamsize>(buffer.size()));
    REQUIRE(file.good());
  }
  const std::string command = std::string("'") + WBC_JAVA + "' -cp '" +
                              WBC_JAVA_CLASSPATH + "' PrintRobotState '" + path + "'";
  int exit_status = -1;
  const std::string output = RunAndCapture(command, &exit_status);
  std::remove(path.c_str());
  INFO("command: " << command << "\noutput:\n" << output);
  REQUIRE(exit_status == 0);
  const Printed java(ParseFields(output));

  CHECK(java.Integer("utime", 0) == state.utime);
  CHECK(java.Integer("seq", 0) == state.seq);
  REQUIRE(java.Integer("num_joints", 0) == state.num_joints);
  for (int i = 0; i < state.num_joints; ++i) {
    INFO("joint " << i);
    CHECK(java.Text("joint_name", i) == state.joint_name[i]);
    CHECK(java.Double("q", i) == state.q[i]);
    CHECK(std::signbit(java.Double("q", i)) == std::signbit(state.q[i]));
    CHECK(java.Double("qd", i) == state.qd[i]);
    CHECK(java.Double("tau", i) == state.tau[i]);
  }
  for (int i = 0; i < 3; ++i) {
    CHECK(java.Double("base_position", i) == state.base_position[i]);
    CHECK(java.Double("base_linear_velocity", i) == state.base_linear_velocity[i]);
    CHECK(java.Double("base_angular_velocity", i) == state.base_angular_velocity[i]);
  }
  for (int i = 0; i < 4; ++i)
    CHECK(java.Double("base_orientation", i) == state.base_orientation[i]);
  REQUIRE(java.Integer("num_wrenches", 0) == state.num_wrenches);
  for (int k = 0; k < state.num_wrenches; ++k) {
    INFO("wrench " << k);
    CHECK(java.Text("wrench_frame", k) == state.wrenches[k].frame);
    for (int i = 0; i < 3; ++i) {
      CHECK(java.Double("wrench_force", 3 * k + i) == state.wrenches[k].force[i]);
      CHECK(java.Double("wrench_torque", 3 * k + i) == state.wrenches[k].torque[i]);
    }
  }
}

TEST_CASE("Java refuses a payload of another type", "[lcmtypes][java]") {
  // The Java side checks the fingerprint too: a joint_command_t payload must
  // not decode as a robot_state_t.
  std::vector<uint8_t> buffer;
  REQUIRE(wbc::lcmtypes::EncodeMessage(MakeJointCommand(), &buffer) > 0);
  const std::string path = std::string(WBC_BINARY_DIR) + "/tests/lcmtypes/command_" +
                           std::to_string(getpid()) + ".bin";
  {
    std::ofstream file(path, std::ios::binary);
    file.write(reinterpret_cast<const char*>(buffer.data()),
               static_cast<std::streamsize>(buffer.size()));
    REQUIRE(file.good());
  }
  const std::string command = std::string("'") + WBC_JAVA + "' -cp '" +
                              WBC_JAVA_CLASSPATH + "' PrintRobotState '" + path +
                              "' 2>/dev/null";
  int exit_status = -1;
  RunAndCapture(command, &exit_status);
  std::remove(path.c_str());
  CHECK(exit_status == 1);
}
