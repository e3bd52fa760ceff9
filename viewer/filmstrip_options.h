#pragma once
// wbc-filmstrip's command line.

#include <string>
#include <vector>

#include "viewer/filmstrip.h"

namespace wbc::viewer {

struct FilmstripOptions {
  bool help = false;
  std::string out;                        // the PNG
  std::string video;                      // and an MP4 (ffmpeg), when not empty
  std::vector<std::string> logs;          // one row each, in order
  std::string channel_prefix = "WBC_";
  std::string mjcf;                       // default: <data>/mjcf/coman_scene.xml
  FilmstripLayout layout;
};

// Throws model::UsageError.
FilmstripOptions ParseFilmstripOptions(const std::vector<std::string>& args);
std::string FilmstripUsage();

}  // namespace wbc::viewer
