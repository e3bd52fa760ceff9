#pragma once
// An OpenGL context for MuJoCo's renderer, through GLFW: a hidden window
// for offscreen rendering (the filmstrip) or a visible one (the live
// viewer). On a machine without a display, run under Xvfb (xvfb-run) with
// Mesa's software renderer.

#include <memory>
#include <string>

struct GLFWwindow;

namespace wbc::viewer {

class GlContext {
 public:
  // Opens a window of width x height pixels (hidden unless `visible`) and
  // makes its context current. Returns nullptr and sets *error to one line
  // saying why when there is no OpenGL (no display, no GL driver).
  static std::unique_ptr<GlContext> Open(int width, int height, bool visible,
                                         const std::string& title, std::string* error);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  GLFWwindow* window() const { return window_; }

 private:
  explicit GlContext(GLFWwindow* window) : window_(window) {}
  GLFWwindow* window_;
};

}  // namespace wbc::viewer
