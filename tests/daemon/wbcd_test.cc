// wbcd as a process: it answers states over LCM, its last command after
// SIGTERM is a hold, and a bad stack file is one line and exit status 1.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "sim/sim_scene.h"
#include "sim/state_builder.h"
#include "tests/support/coman.h"

namespace {

const char* const kUrl = "udpm://239.255.76.67:7720?ttl=0";

pid_t Spawn(const std::vector<std::string>& args, const std::string& stderr_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen(stderr_path.c_str(), "w", stderr);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// Waits up to timeout_s for the child; kills it after that. Returns the exit
// status, or -1 if it had to be killed.
int WaitFor(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

std::string ReadFile(const std::string& path) {
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "r")) {
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0) text.append(buffer, n);
    std::fclose(f);
  }
  return text;
}

// Kills the child if the test ends before it was waited for.
struct ChildGuard {
  ~ChildGuard() {
    if (pid > 0 && waitpid(pid, nullptr, WNOHANG) == 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
  pid_t pid;
};

struct CommandListener {
  void OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &last) ==
        wbc::lcmtypes::DecodeStatus::kOk) {
      ++received;
    }
  }
  wbc::joint_command_t last{};
  int received = 0;
};

TEST_CASE("wbcd answers states, and its last command after SIGTERM is a hold", "[daemon][process]") {
  const std::string log = std::string(WBC_BINARY_DIR) + "/wbcd-test.stderr";
  const pid_t pid = Spawn({WBCD_PATH, "--config", wbc::test::SourcePath("controllers/config/coman_squat.yaml"),
                           "--lcm-url", kUrl},
                          log);
  ChildGuard guard{pid};
  lcm::LCM lcm(kUrl);
  REQUIRE(lcm.good());
  CommandListener listener;
  lcm.subscribe("WBC_COMMAND", &CommandListener::OnCommand, &listener);

  auto robot = wbc::test::LoadComan(false);
  wbc::sim::SimScene scene(wbc::test::SourcePath("mjcf/coman_scene.xml"), robot->joint_names());
  scene.ResetToHome();
  wbc::robot_state_t state{};
  wbc::sim::InitRobotState(scene, &state);
  std::vector<uint8_t> buffer;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (int seq = 0; listener.received < 20 && std::chrono::steady_clock::now() < deadline; ++seq) {
    wbc::sim::FillRobotState(scene, seq, &state);
    const int size = wbc::lcmtypes::EncodeMessage(state, &buffer);
    lcm.publish("WBC_STATE", buffer.data(), size);
    lcm.handleTimeout(20);
  }
  INFO(ReadFile(log));
  REQUIRE(listener.received >= 20);
  CHECK(listener.last.mode == wbc::joint_command_t::MODE_TRACK);

  kill(pid, SIGTERM);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < until) lcm.handleTimeout(20);
  CHECK(WaitFor(pid, 10.0) == 0);
  CHECK(listener.last.mode == wbc::joint_command_t::MODE_HOLD);
}

TEST_CASE("a missing stack file is one line and exit status 1", "[daemon][process]") {
  const std::string log = std::string(WBC_BINARY_DIR) + "/wbcd-bad-config.stderr";
  const pid_t pid = Spawn({WBCD_PATH, "--config", "/nonexistent/stack.yaml", "--lcm-url", kUrl}, log);
  ChildGuard guard{pid};
  CHECK(WaitFor(pid, 20.0) == 1);
  const std::string text = ReadFile(log);
  CHECK_THAT(text, Catch::Contains("/nonexistent/stack.yaml"));
  CHECK(std::count(text.begin(), text.end(), '\n') == 1);
}

}  // namespace
