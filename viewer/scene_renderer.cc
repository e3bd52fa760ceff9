#include "viewer/scene_renderer.h"

#include <algorithm>
#include <stdexcept>

namespace wbc::viewer {
namespace {

// Room for the model's geoms and the decorations (arrows, markers).
constexpr int kMaxSceneGeoms = 2000;

}  // namespace

mjvCamera DefaultCamera() {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  camera.lookat[0] = 0.0;
  camera.lookat[1] = 0.0;
  camera.lookat[2] = 0.45;
  camera.distance = 1.75;
  camera.azimuth = 120.0;
  camera.elevation = -10.0;
  return camera;
}

SceneRenderer::SceneRenderer(RobotScene& scene, int width, int height)
    : scene_(scene), max_width_(width), max_height_(height) {
  mjModel* m = scene.model();
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, width);
  m->vis.global.offheight = std::max(m->vis.global.offheight, height);
  mjv_defaultScene(&mjv_scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(m, &mjv_scene_, kMaxSceneGeoms);
  mjr_makeContext(m, &context_, mjFONTSCALE_150);
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&mjv_scene_);
}

void SceneRenderer::Draw(const mjvCamera& camera, const mjrRect& viewport,
                         const std::vector<Label>& labels) {
  mjvCamera cam = camera;
  mjv_updateScene(scene_.model(), scene_.data(), &option_, nullptr, &cam, mjCAT_ALL, &mjv_scene_);
  scene_.Decorate(&mjv_scene_);
  mjr_render(viewport, &mjv_scene_, &context_);
  for (const Label& label : labels) {
    mjr_overlay(label.font, label.corner, viewport, label.text.c_str(),
                label.second_column.empty() ? nullptr : label.second_column.c_str(), &context_);
  }
}

Image SceneRenderer::RenderImage(const mjvCamera& camera, int width, int height,
                                 const std::vector<Label>& labels) {
  if (width > max_width_ || height > max_height_ || width <= 0 || height <= 0)
    throw std::invalid_argument("SceneRenderer::RenderImage: size out of range");
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const mjrRect viewport{0, 0, width, height};
  Draw(camera, viewport, labels);
  // OpenGL reads rows bottom to top; the image's go top to bottom.
  std::vector<unsigned char> bottom_up(static_cast<size_t>(width) * height * 3);
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &context_);
  Image image(width, height, {0, 0, 0});
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::copy_n(&bottom_up[(height - 1 - y) * row], row, &image.rgb[y * row]);
  return image;
}

void SceneRenderer::RenderWindow(const mjvCamera& camera, const mjrRect& viewport,
                                 const std::vector<Label>& labels) {
  mjr_setBuffer(mjFB_WINDOW, &context_);
  Draw(camera, viewport, labels);
}

}  // namespace wbc::viewer
