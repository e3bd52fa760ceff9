#pragma once
// The paper's Fig. 2 as a picture: one row per run, N frames per row at the
// same N times, evenly spaced from t = 0 to the end of the longest run (a
// shorter run shows its last state), all from one fixed camera. Each frame
// is labelled with its time and the base's height, each row with its run's
// name; links of joints loaded past kNearLimit of their torque limit turn
// orange, over it red (robot_scene.h); the sensors' forces are arrows.

#include <functional>
#include <vector>

#include "viewer/image.h"
#include "viewer/logged_run.h"
#include "viewer/robot_scene.h"
#include "viewer/scene_renderer.h"

namespace wbc::viewer {

struct FilmstripLayout {
  int frames = 6;
  int frame_width = 320;
  int frame_height = 420;
  int gap = 4;  // pixels between frames and rows
};

// The times of the frames: frames >= 1 times from 0 to duration_s (one
// frame: the end).
std::vector<double> FrameTimes(double duration_s, int frames);

// Size of the picture MakeFilmstrip draws for `rows` runs.
int FilmstripWidth(const FilmstripLayout& layout);
int FilmstripHeight(const FilmstripLayout& layout, int rows);

// Throws std::invalid_argument when there is no run or a state does not
// fit the scene's model (its message).
Image MakeFilmstrip(const std::vector<LoggedRun>& runs, const FilmstripLayout& layout,
                    const mjvCamera& camera, RobotScene* scene, SceneRenderer* renderer);

// The runs as a video at real (simulated) time: each video frame the runs
// side by side at the same time, fps frames per second from t = 0 to the
// end of the longest run, handed to `sink`. Its size is
// VideoWidth x VideoHeight, even numbers as H.264 wants them.
int VideoWidth(const FilmstripLayout& layout, int runs);
int VideoHeight(const FilmstripLayout& layout);
void MakeVideo(const std::vector<LoggedRun>& runs, const FilmstripLayout& layout, const mjvCamera& camera,
               int fps, RobotScene* scene, SceneRenderer* renderer,
               const std::function<void(const Image&)>& sink);

}  // namespace wbc::viewer
