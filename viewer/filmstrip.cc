#include "viewer/filmstrip.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace wbc::viewer {
namespace {

constexpr std::array<unsigned char, 3> kBackground{{255, 255, 255}};

// The frame's time and the base's height (how deep the robot is).
std::string FrameText(double t_s, const wbc::robot_state_t& state) {
  char text[64];
  std::snprintf(text, sizeof(text), "t = %.2f s\nbase z %.3f m", t_s, state.base_position[2]);
  return text;
}

double LongestDuration(const std::vector<LoggedRun>& runs) {
  if (runs.empty()) throw std::invalid_argument("a filmstrip needs at least one run");
  double duration = 0.0;
  for (const LoggedRun& run : runs) duration = std::max(duration, run.duration_s());
  return duration;
}

// One run's frame at t_s, labelled with the time (and, with `name`, the
// run's name).
Image RunFrame(const LoggedRun& run, double t_s, bool name, const FilmstripLayout& layout,
               const mjvCamera& camera, RobotScene* scene, SceneRenderer* renderer) {
  const LoggedState& logged = run.At(t_s);
  const std::string error = scene->SetState(logged.state);
  if (!error.empty()) throw std::invalid_argument(run.name + ": " + error);
  scene->SetJointLoads(logged.loads);
  std::vector<Label> labels{{mjGRID_TOPLEFT, mjFONT_NORMAL, FrameText(t_s, logged.state), ""}};
  if (name) labels.push_back({mjGRID_BOTTOMLEFT, mjFONT_NORMAL, run.name, ""});
  return renderer->RenderImage(camera, layout.frame_width, layout.frame_height, labels);
}

}  // namespace

std::vector<double> FrameTimes(double duration_s, int frames) {
  if (frames < 1) throw std::invalid_argument("a filmstrip needs at least one frame");
  if (frames == 1) return {duration_s};
  std::vector<double> t(frames);
  for (int i = 0; i < frames; ++i) t[i] = duration_s * i / (frames - 1);
  return t;
}

int FilmstripWidth(const FilmstripLayout& l) { return l.frames * l.frame_width + (l.frames + 1) * l.gap; }

int FilmstripHeight(const FilmstripLayout& l, int rows) {
  return rows * l.frame_height + (rows + 1) * l.gap;
}

Image MakeFilmstrip(const std::vector<LoggedRun>& runs, const FilmstripLayout& layout,
                    const mjvCamera& camera, RobotScene* scene, SceneRenderer* renderer) {
  const std::vector<double> times = FrameTimes(LongestDuration(runs), layout.frames);
  Image strip(FilmstripWidth(layout), FilmstripHeight(layout, static_cast<int>(runs.size())),
              kBackground);
  for (size_t r = 0; r < runs.size(); ++r) {
    for (size_t f = 0; f < times.size(); ++f) {
      const Image frame = RunFrame(runs[r], times[f], f == 0, layout, camera, scene, renderer);
      strip.Paste(frame, layout.gap + static_cast<int>(f) * (layout.frame_width + layout.gap),
                  layout.gap + static_cast<int>(r) * (layout.frame_height + layout.gap));
    }
  }
  return strip;
}

int VideoWidth(const FilmstripLayout& l, int runs) { return (runs * l.frame_width + 1) / 2 * 2; }
int VideoHeight(const FilmstripLayout& l) { return (l.frame_height + 1) / 2 * 2; }

void MakeVideo(const std::vector<LoggedRun>& runs, const FilmstripLayout& layout, const mjvCamera& camera,
               int fps, RobotScene* scene, SceneRenderer* renderer,
               const std::function<void(const Image&)>& sink) {
  const double duration = LongestDuration(runs);
  Image frame(VideoWidth(layout, static_cast<int>(runs.size())), VideoHeight(layout), kBackground);
  for (int k = 0; k <= static_cast<int>(duration * fps); ++k) {
    for (size_t r = 0; r < runs.size(); ++r) {
      frame.Paste(RunFrame(runs[r], static_cast<double>(k) / fps, true, layout, camera, scene, renderer),
                  static_cast<int>(r) * layout.frame_width, 0);
    }
    sink(frame);
  }
}

}  // namespace wbc::viewer
