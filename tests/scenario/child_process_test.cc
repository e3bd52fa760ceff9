// ChildProcess: exit detection, SIGTERM, escalation to SIGKILL, log capture.

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "scenario/child_process.h"

namespace wbc::scenario {
namespace {

std::string LogPath(const std::string& name) {
  return std::string(WBC_BINARY_DIR) + "/child_process_test_" + name + ".log";
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("a child's output goes to its log and its exit status is reported") {
  std::remove(LogPath("echo").c_str());
  ChildProcess p({"/bin/sh", "-c", "echo hello; echo oops >&2; exit 3"}, LogPath("echo"));
  while (p.Running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK(p.ExitDescription() == "exited with status 3");
  const std::string log = Read(LogPath("echo"));
  CHECK_THAT(log, Catch::Contains("hello"));
  CHECK_THAT(log, Catch::Contains("oops"));
  CHECK(p.Stop(0.1));  // already ended
}

TEST_CASE("Stop ends a child with SIGTERM, or SIGKILL when it ignores SIGTERM") {
  ChildProcess polite({"/bin/sleep", "30"}, LogPath("sleep"));
  CHECK(polite.Running());
  CHECK(polite.Stop(5.0));
  CHECK_FALSE(polite.Running());
  CHECK(polite.ExitDescription() == "killed by signal 15");

  // The shell ignores SIGTERM and so does the sleep it starts.
  std::remove(LogPath("stubborn").c_str());
  ChildProcess stubborn({"/bin/sh", "-c", "trap '' TERM; echo ready; while true; do sleep 1; done"},
                        LogPath("stubborn"));
  while (Read(LogPath("stubborn")).find("ready") == std::string::npos) {
    REQUIRE(stubborn.Running());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  CHECK_FALSE(stubborn.Stop(0.3));  // needed SIGKILL
  CHECK_FALSE(stubborn.Running());
  CHECK(stubborn.ExitDescription() == "killed by signal 9");
}

TEST_CASE("a missing executable is an error that names it") {
  CHECK_THROWS_WITH(ChildProcess({"/nonexistent/wbcd"}, LogPath("missing")),
                    Catch::Contains("/nonexistent/wbcd") && Catch::Contains("--daemon-bin"));
}

}  // namespace wbc::scenario
