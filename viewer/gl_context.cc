#include "viewer/gl_context.h"

#include <cstdlib>

#include <GLFW/glfw3.h>

namespace wbc::viewer {
namespace {

// GLFW reports why a call failed through a callback; the last text is kept
// for the one-line error.
std::string& LastGlfwError() {
  static std::string text;
  return text;
}

void KeepGlfwError(int, const char* description) { LastGlfwError() = description; }

}  // namespace

std::unique_ptr<GlContext> GlContext::Open(int width, int height, bool visible,
                                           const std::string& title, std::string* error) {
  glfwSetErrorCallback(KeepGlfwError);
  if (std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr) {
    *error = "no display (DISPLAY is not set): run under xvfb-run, or on a desktop";
    return nullptr;
  }
  if (glfwInit() != GLFW_TRUE) {
    *error = "no OpenGL: GLFW could not start (" + LastGlfwError() + ")";
    return nullptr;
  }
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window == nullptr) {
    *error = "no OpenGL: GLFW could not open a window (" + LastGlfwError() + ")";
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(visible ? 1 : 0);
  return std::unique_ptr<GlContext>(new GlContext(window));
}

GlContext::~GlContext() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace wbc::viewer
