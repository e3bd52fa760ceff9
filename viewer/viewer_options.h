#pragma once
// wbc-viewer's command line.

#include <string>
#include <vector>

namespace wbc::viewer {

struct ViewerOptions {
  bool help = false;
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string channel_prefix = "WBC_";
  std::string log;         // replay this LCM log instead of following the bus
  double speed = 1.0;      // replay speed (simulated seconds per wall second)
  double start_s = 0.0;    // replay from this simulated time
  std::string mjcf;        // default: <data>/mjcf/coman_scene.xml
  std::string stack;       // names the tasks' base frames (targets); optional
  int width = 960, height = 720;
  std::string screenshot;  // draw one frame into this PNG and exit
  double timeout_s = 5.0;  // --screenshot: how long to wait for a state
};

// Throws model::UsageError.
ViewerOptions ParseViewerOptions(const std::vector<std::string>& args);
std::string ViewerUsage();

}  // namespace wbc::viewer
