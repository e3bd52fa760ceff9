#pragma once
// MuJoCo's renderer drawing a RobotScene: into an image (the offscreen
// buffer, read back) or into the current window. Needs a current OpenGL
// context (GlContext) for its whole life.

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "viewer/image.h"
#include "viewer/robot_scene.h"

namespace wbc::viewer {

// Text drawn over the picture in one corner (mjGRID_TOPLEFT, ...).
struct Label {
  int corner = mjGRID_TOPLEFT;
  int font = mjFONT_BIG;  // mjFONT_NORMAL, mjFONT_BIG
  std::string text;
  std::string second_column;  // right-aligned column beside `text`; may be empty
};

// The fixed camera of pictures that are compared (a filmstrip's frames):
// looking at the robot's waist height from its front left.
mjvCamera DefaultCamera();

class SceneRenderer {
 public:
  // Offscreen images up to width x height pixels.
  SceneRenderer(RobotScene& scene, int width, int height);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // The scene as seen from `camera`, width x height (at most the
  // constructor's), rows top to bottom.
  Image RenderImage(const mjvCamera& camera, int width, int height,
                    const std::vector<Label>& labels);

  // Into the current window's framebuffer, in `viewport`.
  void RenderWindow(const mjvCamera& camera, const mjrRect& viewport,
                    const std::vector<Label>& labels);

  // MuJoCo's visualisation flags (e.g. show the sites).
  mjvOption& option() { return option_; }
  // The scene last drawn (its cameras: what mjv_moveCamera scales by).
  const mjvScene* scene() const { return &mjv_scene_; }

 private:
  void Draw(const mjvCamera& camera, const mjrRect& viewport, const std::vector<Label>& labels);

  RobotScene& scene_;
  mjvScene mjv_scene_;
  mjvOption option_;
  mjrContext context_;
  int max_width_, max_height_;
};

}  // namespace wbc::viewer
