#include "scenario/filmstrip_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "scenario/child_process.h"
#include "viewer/exit_codes.h"

namespace wbc::scenario {
namespace {

// The squat's six rows of six frames take 3.5 s under Xvfb with Mesa's
// software renderer, its video 30 frames a second of six runs about 80 ms a
// run's frame; a wedged X server must not hang the runner.
constexpr double kFilmstripTimeoutS = 120.0;
constexpr double kVideoTimeoutS = 1800.0;

// `name` on PATH, or "".
std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const auto colon = dirs.find(':', start);
    const std::string candidate = dirs.substr(start, colon - start) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return "";
}

// The last line of the child's log (its one-line reason).
std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

std::vector<std::string> FilmstripCommand(const FilmstripRequest& r, bool display,
                                          const std::string& xvfb_run) {
  std::vector<std::string> argv;
  if (!display && !xvfb_run.empty()) {
    // -a finds a free display from -n on; starting from one drawn from the
    // pid keeps two runners started together off each other's number.
    argv = {xvfb_run, "-a", "-n", std::to_string(100 + getpid() % 400), "-s",
            "-screen 0 1024x768x24"};
  }
  argv.insert(argv.end(), {r.program, "--out", r.out_dir + "/filmstrip.png", "--frames",
                           std::to_string(r.frames), "--channel-prefix", r.channel_prefix});
  if (!r.video.empty()) argv.insert(argv.end(), {"--video", r.video});
  argv.insert(argv.end(), r.logs.begin(), r.logs.end());
  return argv;
}

std::string DrawFilmstrip(const FilmstripRequest& request, std::string* png) {
  const bool display = std::getenv("DISPLAY") != nullptr;
  const std::string xvfb_run = display ? "" : FindOnPath("xvfb-run");
  if (!display && xvfb_run.empty())
    return "no display and no xvfb-run (Debian: xvfb, xauth, libgl1-mesa-dri; scripts/setup installs them)";
  const std::string log = request.out_dir + "/filmstrip.log";
  std::filesystem::remove(log);
  ChildProcess child(FilmstripCommand(request, display, xvfb_run), log);
  const double timeout_s = request.video.empty() ? kFilmstripTimeoutS : kVideoTimeoutS;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (child.Running()) {
    if (std::chrono::steady_clock::now() > deadline) {
      child.Stop(2.0);
      return "wbc-filmstrip did not finish within " + std::to_string(static_cast<int>(timeout_s)) +
             " s; see " + log;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (child.ExitStatus() == 0) {
    *png = request.out_dir + "/filmstrip.png";
    // wbc-filmstrip's one line when the video could not be made.
    const std::string last = LastLine(log);
    return last.find("no video") == std::string::npos ? "" : last;
  }
  if (child.ExitStatus() == wbc::viewer::kExitNoOpenGl) return LastLine(log);
  return "wbc-filmstrip " + child.ExitDescription() + ": " + LastLine(log) + " (" + log + ")";
}

}  // namespace wbc::scenario
