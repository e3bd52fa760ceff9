// wbc-viewer: the robot as the bus (or a recorded log) says it is, in a
// window. See wbc-viewer --help.

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <GLFW/glfw3.h>

#include "model/program_main.h"
#include "scenario/stack_names.h"
#include "viewer/bus_feed.h"
#include "viewer/exit_codes.h"
#include "viewer/gl_context.h"
#include "viewer/load_table.h"
#include "viewer/log_player.h"
#include "viewer/scene_renderer.h"
#include "viewer/viewer_options.h"

namespace {

using namespace wbc::viewer;
using Clock = std::chrono::steady_clock;
constexpr int kExitNoState = 4;

struct Loaded {
  std::unique_ptr<RobotScene> scene;
  std::optional<LoggedRun> run;
  std::map<std::string, std::string> base_links;  // task -> base_link, from --stack
};

Loaded Load(const ViewerOptions& o) {
  Loaded loaded;
  loaded.scene = std::make_unique<RobotScene>(o.mjcf);
  if (!o.log.empty()) loaded.run = ReadLoggedRun(o.log, o.channel_prefix, o.log);
  if (!o.stack.empty()) loaded.base_links = wbc::scenario::LoadStackNames(o.stack).base_link;
  return loaded;
}

// The window's input: the camera under the mouse, the player's keys.
struct Input {
  mjvCamera camera = DefaultCamera();
  LogPlayer* player = nullptr;
  bool left = false, right = false;
  double x = 0, y = 0;
  mjModel* model = nullptr;
  const mjvScene* scene = nullptr;  // the last drawn: mjv_moveCamera scales by its camera
};

void OnKey(GLFWwindow* window, int key, int, int action, int) {
  if (action == GLFW_RELEASE) return;
  Input& in = *static_cast<Input*>(glfwGetWindowUserPointer(window));
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
  if (in.player == nullptr) return;
  if (key == GLFW_KEY_SPACE) in.player->TogglePause();
  if (key == GLFW_KEY_RIGHT) in.player->Step();
  if (key == GLFW_KEY_UP) in.player->SetSpeed(in.player->speed() * 2.0);
  if (key == GLFW_KEY_DOWN) in.player->SetSpeed(in.player->speed() / 2.0);
  if (key == GLFW_KEY_BACKSPACE) in.player->Restart();
}

void OnButton(GLFWwindow* window, int, int, int) {
  Input& in = *static_cast<Input*>(glfwGetWindowUserPointer(window));
  in.left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  in.right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  glfwGetCursorPos(window, &in.x, &in.y);
}

void OnMove(GLFWwindow* window, double x, double y) {
  Input& in = *static_cast<Input*>(glfwGetWindowUserPointer(window));
  const double dx = x - in.x, dy = y - in.y;
  in.x = x;
  in.y = y;
  if (!in.left && !in.right) return;
  int width = 1, height = 1;
  glfwGetWindowSize(window, &width, &height);
  const int action = in.left ? mjMOUSE_ROTATE_V : mjMOUSE_MOVE_V;
  mjv_moveCamera(in.model, action, dx / height, dy / height, in.scene, &in.camera);
}

void OnScroll(GLFWwindow* window, double, double dy) {
  Input& in = *static_cast<Input*>(glfwGetWindowUserPointer(window));
  mjv_moveCamera(in.model, mjMOUSE_ZOOM, 0, -0.05 * dy, in.scene, &in.camera);
}

// The table of the most loaded joints, top right.
constexpr int kLoadRows = 4;
Label LoadLabel(const std::vector<JointLoad>& measured, const std::vector<JointLoad>& predicted) {
  const LoadTable table = MostLoaded(measured, predicted, kLoadRows);
  return {mjGRID_TOPRIGHT, mjFONT_NORMAL, table.joints, table.values};
}

std::string PlayerText(const LogPlayer& p) {
  char text[96];
  std::snprintf(text, sizeof(text), "t = %.3f s   speed x%g%s", p.t_s(), p.speed(),
                p.paused() ? "   paused" : p.at_end() ? "   end" : "");
  return text;
}

int Run(const ViewerOptions& o, Loaded& loaded) {
  std::string error;
  const bool shot = !o.screenshot.empty();
  const auto gl = GlContext::Open(o.width, o.height, /*visible=*/!shot, "wbc-viewer", &error);
  if (!gl) {
    std::fprintf(stderr, "wbc-viewer: %s\n", error.c_str());
    return kExitNoOpenGl;
  }
  RobotScene& scene = *loaded.scene;
  SceneRenderer renderer(scene, o.width, o.height);
  std::unique_ptr<lcm::LCM> lcm;
  std::unique_ptr<BusFeed> feed;
  std::unique_ptr<LogPlayer> player;
  if (loaded.run) {
    player = std::make_unique<LogPlayer>(*loaded.run, o.speed);
    player->Seek(o.start_s);
  } else {
    lcm = std::make_unique<lcm::LCM>(o.lcm_url);
    if (!lcm->good()) throw std::runtime_error("cannot open LCM at " + o.lcm_url);
    feed = std::make_unique<BusFeed>(lcm.get(), o.channel_prefix, loaded.base_links);
  }
  Input input;
  input.player = player.get();
  input.model = scene.model();
  input.scene = renderer.scene();
  GLFWwindow* window = gl->window();
  glfwSetWindowUserPointer(window, &input);
  glfwSetKeyCallback(window, OnKey);
  glfwSetMouseButtonCallback(window, OnButton);
  glfwSetCursorPosCallback(window, OnMove);
  glfwSetScrollCallback(window, OnScroll);

  const auto start = Clock::now();
  auto last = start;
  while (!glfwWindowShouldClose(window) && !wbc::model::StopRequested()) {
    const auto now = Clock::now();
    std::vector<Label> labels;
    bool have_state = true;
    if (player) {
      player->Advance(std::chrono::duration<double>(now - last).count());
      const LoggedState& s = player->Current();
      const std::string problem = scene.SetState(s.state);
      if (!problem.empty()) throw std::runtime_error(o.log + ": " + problem);
      scene.SetJointLoads(s.loads);
      scene.SetMarkers(player->Targets(loaded.base_links).Markers(scene));
      labels.push_back(LoadLabel(s.loads, s.predicted));
      labels.push_back({mjGRID_TOPLEFT, mjFONT_NORMAL, PlayerText(*player), ""});
      labels.push_back({mjGRID_BOTTOMLEFT, mjFONT_NORMAL,
                        "space pause, right step\nup/down speed, backspace restart", ""});
    } else {
      feed->Poll();
      have_state = feed->has_state();
      if (have_state) {
        const std::string problem = scene.SetState(feed->state());
        scene.SetJointLoads(feed->Loads());
        scene.SetMarkers(feed->targets().Markers(scene));
        labels.push_back(LoadLabel(feed->Loads(), feed->predicted()));
        char text[128];
        std::snprintf(text, sizeof(text), "%s   t = %.3f s   states %lld",
                      problem.empty() ? "live" : problem.c_str(), feed->state().utime * 1e-6,
                      static_cast<long long>(feed->states()));
        labels.push_back({mjGRID_TOPLEFT, mjFONT_NORMAL, text, ""});
      } else {
        labels.push_back({mjGRID_TOPLEFT, mjFONT_NORMAL, "waiting for " + o.channel_prefix + "STATE on " + o.lcm_url, ""});
      }
    }
    last = now;
    if (shot) {
      if (have_state) {
        WritePng(renderer.RenderImage(input.camera, o.width, o.height, labels), o.screenshot);
        std::printf("wbc-viewer: %s\n", o.screenshot.c_str());
        return 0;
      }
      if (std::chrono::duration<double>(now - start).count() > o.timeout_s) {
        std::fprintf(stderr, "wbc-viewer: no %sSTATE on %s within %g s\n", o.channel_prefix.c_str(),
                     o.lcm_url.c_str(), o.timeout_s);
        return kExitNoState;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    renderer.RenderWindow(input.camera, mjrRect{0, 0, width, height}, labels);
    glfwSwapBuffers(window);
    glfwPollEvents();
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return wbc::model::ProgramMain<ViewerOptions, Loaded>("wbc-viewer", argc, argv, ParseViewerOptions,
                                                       ViewerUsage, Load, Run);
}
