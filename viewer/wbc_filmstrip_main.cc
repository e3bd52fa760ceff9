// wbc-filmstrip: the runs of LCM logs as one picture (the paper's Fig. 2).
// See wbc-filmstrip --help and viewer/filmstrip.h.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "model/program_main.h"
#include "viewer/filmstrip.h"
#include "viewer/exit_codes.h"
#include "viewer/filmstrip_options.h"
#include "viewer/gl_context.h"
#include "viewer/video_pipe.h"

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

constexpr int kVideoFps = 30;

// The video, or one line on stdout why there is none (the picture stands).
void WriteVideo(const FilmstripOptions& o, Loaded& loaded, SceneRenderer* renderer) {
  const int runs = static_cast<int>(loaded.runs.size());
  VideoPipe video;
  std::string error;
  if (!video.Open(o.video, VideoWidth(o.layout, runs), VideoHeight(o.layout), kVideoFps, &error)) {
    std::printf("wbc-filmstrip: %s\n", error.c_str());
    return;
  }
  int frames = 0;
  MakeVideo(loaded.runs, o.layout, DefaultCamera(), kVideoFps, loaded.scene.get(), renderer,
            [&](const Image& frame) {
              video.Write(frame);
              ++frames;
            });
  if (!video.Close(&error)) {
    std::printf("wbc-filmstrip: %s\n", error.c_str());
    return;
  }
  std::printf("wbc-filmstrip: %s (%d frames at %d per second)\n", o.video.c_str(), frames, kVideoFps);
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
  if (!o.video.empty()) WriteVideo(o, loaded, &renderer);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return wbc::model::ProgramMain<FilmstripOptions, Loaded>("wbc-filmstrip", argc, argv,
                                                          ParseFilmstripOptions, FilmstripUsage,
                                                          Load, Run);
}
