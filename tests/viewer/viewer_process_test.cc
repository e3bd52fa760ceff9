// wbc-filmstrip, wbc-viewer and wbc-scenario --snapshots as processes:
// pictures drawn under xvfb-run (Mesa's software renderer) from logs, from
// the bus and from a real run, and the one-line refusal without a display.

#include <sys/wait.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <catch2/catch.hpp>

#include "tests/support/program_run.h"
#include "tests/viewer/synthetic_log.h"
#include "viewer/filmstrip.h"
#include "viewer/image.h"

namespace {

using namespace wbc::viewer;
namespace fs = std::filesystem;
using wbc::test::RunProgram;

const std::string kXvfbRun = "/usr/bin/xvfb-run";

std::string TestDir(const std::string& name) {
  const std::string dir = std::string(WBC_BINARY_DIR) + "/viewer-process-test-" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// argv under xvfb-run, on a display of its own from `display` on.
std::vector<std::string> UnderXvfb(int display, std::vector<std::string> argv) {
  REQUIRE(fs::exists(kXvfbRun));  // scripts/setup installs xvfb
  std::vector<std::string> wrapped{kXvfbRun, "-a", "-n", std::to_string(display), "-s",
                                   "-screen 0 1024x768x24"};
  wrapped.insert(wrapped.end(), argv.begin(), argv.end());
  return wrapped;
}

// argv without a display.
std::vector<std::string> WithoutDisplay(std::vector<std::string> argv) {
  argv.insert(argv.begin(), {"/usr/bin/env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY"});
  return argv;
}

// A log of the robot standing for 50 states; with `away`, its base 5 m to
// the side, out of the camera's view.
std::string StandingLog(const std::string& dir, const std::string& name, bool away) {
  RobotScene scene(wbc::test::SceneMjcf());
  const std::string path = dir + "/" + name + ".lcmlog";
  wbc::test::LogWriter log(path);
  wbc::robot_state_t s = wbc::test::HomeState(scene);
  if (away) s.base_position[1] += 5.0;
  for (int k = 0; k < 50; ++k) {
    s.seq = k;
    s.utime = 1000 * k;
    log.Write("WBC_STATE", s);
    log.Write("WBC_STATUS", wbc::test::StatusFor(k, {}));
  }
  return path;
}

// Pixels of two same-sized images that differ by more than 30 in a channel.
int DifferingPixels(const Image& a, const Image& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  int n = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(a.rgb[i + c] - b.rgb[i + c]) > 30) {
        ++n;
        break;
      }
    }
  }
  return n;
}

}  // namespace

TEST_CASE("wbc-filmstrip draws a row per log whose robot's pixels differ from the background") {
  const std::string dir = TestDir("filmstrip");
  const std::string robot = StandingLog(dir, "robot", false);
  const std::string empty = StandingLog(dir, "empty", true);
  const auto run = RunProgram(UnderXvfb(200, {WBC_FILMSTRIP_EXE, "--out", dir + "/strip.png", "--frames",
                                              "2", "--frame-size", "160x200", robot, empty}),
                              120.0);
  INFO(run.out << run.err);
  REQUIRE(run.exit_code == 0);
  const Image strip = ReadPng(dir + "/strip.png");
  FilmstripLayout layout;
  layout.frames = 2;
  layout.frame_width = 160;
  layout.frame_height = 200;
  REQUIRE(strip.width == FilmstripWidth(layout));
  REQUIRE(strip.height == FilmstripHeight(layout, 2));
  // The second frame of each row (no row label), below the time label: the
  // row with the robot against the row without it.
  Image with(140, 120, {0, 0, 0}), without(140, 120, {0, 0, 0});
  const int x = layout.gap * 2 + layout.frame_width + 10, y = layout.gap + 70;
  for (int row = 0; row < 120; ++row) {
    for (int col = 0; col < 140; ++col) {
      std::copy_n(strip.Pixel(x + col, y + row), 3, &with.rgb[3 * (row * 140 + col)]);
      std::copy_n(strip.Pixel(x + col, y + layout.frame_height + layout.gap + row), 3,
                  &without.rgb[3 * (row * 140 + col)]);
    }
  }
  // The robot covers a good part of the frame's middle.
  CHECK(DifferingPixels(with, without) > 140 * 120 / 10);
}

TEST_CASE("wbc-filmstrip without a display says why in one line and exits 3") {
  const std::string dir = TestDir("filmstrip-no-display");
  const std::string robot = StandingLog(dir, "robot", false);
  const auto run = RunProgram(WithoutDisplay({WBC_FILMSTRIP_EXE, "--out", dir + "/strip.png", robot}));
  REQUIRE(run.exit_code == 3);
  REQUIRE(run.err.find("no display") != std::string::npos);
  REQUIRE(std::count(run.err.begin(), run.err.end(), '\n') == 1);
  REQUIRE_FALSE(fs::exists(dir + "/strip.png"));
}

TEST_CASE("wbc-filmstrip refuses a missing log and bad options with exit 2") {
  const std::string dir = TestDir("filmstrip-bad");
  auto run = RunProgram({WBC_FILMSTRIP_EXE, "--out", dir + "/x.png", dir + "/missing.lcmlog"});
  REQUIRE(run.exit_code == 2);
  REQUIRE(run.err.find("missing.lcmlog") != std::string::npos);
  run = RunProgram({WBC_FILMSTRIP_EXE, "--frame-size", "10x10", "--out", "x.png", "a.lcmlog"});
  REQUIRE(run.exit_code == 2);
  run = RunProgram({WBC_FILMSTRIP_EXE, "a.lcmlog"});
  REQUIRE(run.exit_code == 2);
  REQUIRE(run.err.find("--out") != std::string::npos);
  run = RunProgram({WBC_FILMSTRIP_EXE, "--help"});
  REQUIRE(run.exit_code == 0);
  REQUIRE(run.out.find("usage: wbc-filmstrip") != std::string::npos);
}

TEST_CASE("wbc-viewer draws a logged state, a state from the bus, and says why it cannot") {
  const std::string dir = TestDir("viewer");
  const std::string robot = StandingLog(dir, "robot", false);
  SECTION("a log, at a time of the run") {
    const auto run = RunProgram(UnderXvfb(220, {WBC_VIEWER_EXE, "--log", robot, "--start", "0.02",
                                                "--size", "320x240", "--screenshot", dir + "/log.png"}),
                                120.0);
    INFO(run.out << run.err);
    REQUIRE(run.exit_code == 0);
    const Image shot = ReadPng(dir + "/log.png");
    REQUIRE(shot.width == 320);
    REQUIRE(shot.height == 240);
  }
  SECTION("the bus: the first state published") {
    const std::string url = "udpm://239.255.76.67:7706?ttl=0";
    std::atomic<bool> done{false};
    std::thread publisher([&] {
      lcm::LCM lcm(url);
      RobotScene scene(wbc::test::SceneMjcf());
      wbc::robot_state_t s = wbc::test::HomeState(scene);
      std::vector<uint8_t> buffer;
      for (int k = 0; !done && k < 30000; ++k) {
        s.seq = k;
        const int size = wbc::lcmtypes::EncodeMessage(s, &buffer);
        lcm.publish("WBC_STATE", buffer.data(), size);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
    const auto run = RunProgram(UnderXvfb(240, {WBC_VIEWER_EXE, "--lcm-url", url, "--size", "320x240",
                                                "--screenshot", dir + "/bus.png", "--timeout", "30"}),
                                120.0);
    done = true;
    publisher.join();
    INFO(run.out << run.err);
    REQUIRE(run.exit_code == 0);
    REQUIRE(ReadPng(dir + "/bus.png").width == 320);
  }
  SECTION("nothing on the bus: exit 4 after the timeout") {
    const auto run = RunProgram(UnderXvfb(260, {WBC_VIEWER_EXE, "--lcm-url", "udpm://239.255.76.67:7708?ttl=0",
                                                "--screenshot", dir + "/none.png", "--timeout", "0.5"}),
                                120.0);
    REQUIRE(run.exit_code == 4);
    REQUIRE(run.err.find("no WBC_STATE") != std::string::npos);
  }
  SECTION("no display") {
    const auto run = RunProgram(WithoutDisplay({WBC_VIEWER_EXE, "--log", robot}));
    REQUIRE(run.exit_code == 3);
    REQUIRE(run.err.find("no display") != std::string::npos);
  }
}

TEST_CASE("wbc-scenario --snapshots leaves a filmstrip of the real run, or one line why not") {
  const std::string dir = TestDir("scenario");
  const std::vector<std::string> scenario{WBC_SCENARIO_EXE, "run",
                                          std::string(WBC_SOURCE_DIR) + "/tests/scenario/reach.yaml",
                                          "--snapshots", "3", "--lcm-url",
                                          "udpm://239.255.76.67:7707?ttl=0"};
  SECTION("without a display, under xvfb-run") {
    std::vector<std::string> argv = WithoutDisplay(scenario);
    argv.insert(argv.end(), {"--out", dir + "/xvfb"});
    const auto run = RunProgram(argv, 300.0);
    INFO(run.out << run.err);
    REQUIRE(run.exit_code == 0);
    REQUIRE(run.out.find("filmstrip: " + dir + "/xvfb/filmstrip.png") != std::string::npos);
    FilmstripLayout layout;
    layout.frames = 3;
    const Image strip = ReadPng(dir + "/xvfb/filmstrip.png");
    REQUIRE(strip.width == FilmstripWidth(layout));
    REQUIRE(strip.height == FilmstripHeight(layout, 1));
  }
  SECTION("without any way to OpenGL: the checks still pass") {
    std::vector<std::string> argv = WithoutDisplay(scenario);
    argv.insert(argv.begin() + 5, "PATH=/nonexistent");  // no xvfb-run
    argv.insert(argv.end(), {"--out", dir + "/none"});
    const auto run = RunProgram(argv, 300.0);
    INFO(run.out << run.err);
    REQUIRE(run.exit_code == 0);
    REQUIRE(run.out.find("no filmstrip: no display and no xvfb-run") != std::string::npos);
    REQUIRE_FALSE(fs::exists(dir + "/none/filmstrip.png"));
  }
}

TEST_CASE("wbc-filmstrip --video writes an MP4 through ffmpeg, or says in one line that it cannot") {
  const std::string dir = TestDir("video");
  const std::string robot = StandingLog(dir, "robot", false);
  const auto run = RunProgram(UnderXvfb(280, {WBC_FILMSTRIP_EXE, "--out", dir + "/strip.png", "--video",
                                              dir + "/run.mp4", "--frame-size", "160x200", robot}),
                              120.0);
  INFO(run.out << run.err);
  REQUIRE(run.exit_code == 0);
  REQUIRE(fs::exists(dir + "/strip.png"));
  // ffmpeg is optional (scripts/setup does not install it): both answers are
  // checked, whichever this machine gives.
  if (std::system("command -v ffmpeg > /dev/null 2>&1") == 0) {
    // 50 states of 1 ms: t = 0 to 0.049 s, two frames at 30 per second.
    REQUIRE(run.out.find("run.mp4 (2 frames at 30 per second)") != std::string::npos);
    REQUIRE(fs::file_size(dir + "/run.mp4") > 1000);
  } else {
    REQUIRE(run.out.find("no video: ffmpeg is not installed") != std::string::npos);
    REQUIRE_FALSE(fs::exists(dir + "/run.mp4"));
  }
}
