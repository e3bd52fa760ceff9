#pragma once
// The scenario's filmstrip (--snapshots N): wbc-filmstrip run on the runs'
// LCM logs into DIR/filmstrip.png, as a child process with its output in
// DIR/filmstrip.log. Without a display (DISPLAY unset) it runs under
// xvfb-run when that is installed. The runner keeps OpenGL out of its own
// process: a machine without it still runs the scenario and is told in one
// line why there is no picture.

#include <string>
#include <vector>

namespace wbc::scenario {

struct FilmstripRequest {
  std::string program;            // wbc-filmstrip
  std::vector<std::string> logs;  // DIR/RUN.lcmlog, one row each
  std::string out_dir;            // DIR
  std::string channel_prefix;
  int frames = 6;
  std::string video;  // also this MP4 (wbc-filmstrip --video), when not empty
};

// The command line it runs: [xvfb-run -a -n N -s ...] wbc-filmstrip ...
// (xvfb-run when `display` is false and xvfb_run is not empty).
std::vector<std::string> FilmstripCommand(const FilmstripRequest& request, bool display,
                                          const std::string& xvfb_run);

// Draws it. Returns "" and sets *png on success, else one line saying why
// there is no picture (no OpenGL, no xvfb-run, the program failing: see
// DIR/filmstrip.log).
std::string DrawFilmstrip(const FilmstripRequest& request, std::string* png);

}  // namespace wbc::scenario
