// wbc-filmstrip: the runs of LCM logs as one picture (the paper's Fig. 2).
// See wbc-filmstrip --help and viewer/filmstrip.h.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "model/program_main.h"
#include "viewer/filmstrip.h"
#include "viewer/filmstrip_options.h"
#include "viewer/gl_context.h"

namespace {

using namespace wbc::viewer;

struct Loaded {
  std::vector<LoggedRun> runs;
  std::unique_ptr<RobotScene> scene;
};

Loaded Load(const FilmstripOptions& o) {
  Loaded loaded;
  for (const std::string& log : o.logs)
    loaded.runs.push_back(ReadLoggedRun(log, o.channel_prefix, std::filesystem::path(log).stem().string()));
  loaded.scene = std::make_unique<RobotScene>(o.mjcf);
  return loaded;
}

int Run(const FilmstripOptions& o, Loaded& loaded) {
  std::string error;
  // The context's own window is never shown: frames go to the offscreen buffer.
  const auto gl = GlContext::Open(64, 64, /*visible=*/false, "wbc-filmstrip", &error);
  if (!gl) {
    std::fprintf(stderr, "wbc-filmstrip: %s\n", error.c_str());
    return kExitNoOpenGl;
  }
  SceneRenderer renderer(*loaded.scene, o.layout.frame_width, o.layout.frame_height);
  const Image strip = MakeFilmstrip(loaded.runs, o.layout, DefaultCamera(), loaded.scene.get(), &renderer);
  WritePng(strip, o.out);
  std::printf("wbc-filmstrip: %s (%d x %d pixels, %zu rows of %d frames)\n", o.out.c_str(),
              strip.width, strip.height, loaded.runs.size(), o.layout.frames);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return wbc::model::ProgramMain<FilmstripOptions, Loaded>("wbc-filmstrip", argc, argv,
                                                          ParseFilmstripOptions, FilmstripUsage,
                                                          Load, Run);
}
