#include "viewer/viewer_options.h"

#include "model/command_line.h"
#include "model/data_path.h"
#include "viewer/pixel_size.h"

namespace wbc::viewer {

ViewerOptions ParseViewerOptions(const std::vector<std::string>& args) {
  ViewerOptions o;
  o.mjcf = model::DataPath("mjcf/coman_scene.xml");
  for (model::ArgumentCursor a(args); a.Next();) {
    const std::string& name = a.name();
    if (name == "--help" || name == "-h") {
      a.NoValue();
      o.help = true;
    } else if (name == "--lcm-url") {
      o.lcm_url = a.Value();
    } else if (name == "--channel-prefix") {
      o.channel_prefix = a.Value();
    } else if (name == "--log") {
      o.log = a.Value();
    } else if (name == "--speed") {
      o.speed = a.Number(0.0, false);
    } else if (name == "--start") {
      o.start_s = a.Number(0.0, true);
    } else if (name == "--mjcf") {
      o.mjcf = a.Value();
    } else if (name == "--stack") {
      o.stack = a.Value();
    } else if (name == "--size") {
      ParsePixelSize(name, a.Value(), 64, 4096, &o.width, &o.height);
    } else if (name == "--screenshot") {
      o.screenshot = a.Value();
    } else if (name == "--timeout") {
      o.timeout_s = a.Number(0.0, false);
    } else {
      a.Unknown();
    }
  }
  return o;
}

std::string ViewerUsage() {
  return R"(usage: wbc-viewer [options]
       wbc-viewer --log RUN.lcmlog [options]

Shows the robot as the bus says it is, in a window: it follows WBC_STATE
(the robot posed from each state, kinematics only: it never steps physics),
WBC_STATUS (a link whose joint's measured torque passes 60 % of its limit in
the torque constraint turns towards orange, over the limit red) and
WBC_REFERENCE (each Cartesian task's latest target, a green ball); the
force/torque sensors' forces are green arrows. With --log it replays a
recorded run (wbc-scenario's RUN.lcmlog, lcm-logger's files) on the run's
own simulated time, at --speed.

Keys: space pause / resume, right arrow one state forward (paused), up /
down speed x2 / /2, backspace back to the start, escape quit. Mouse: left
drag turns the camera, right drag moves it, the wheel zooms.

Needs a display (X11 or Wayland) with OpenGL; without one it exits with
status 3 and says why. Exit status: 0 closed, 2 bad usage or an unreadable
log, model or stack file, 3 no display or OpenGL, 4 --screenshot got no
state within --timeout.

options:
  --lcm-url URL        LCM provider (default udpm://239.255.76.67:7667?ttl=0)
  --channel-prefix P   channel prefix (default WBC_)
  --log FILE           replay this LCM log instead of following the bus
  --speed X            replay speed, > 0 (default 1: real time)
  --start T            replay from simulated time T, s (default 0)
  --stack FILE         the daemon's stack file, for the tasks' base frames
                       (targets in a link's frame); without it targets are
                       taken as world positions
  --mjcf FILE          the scene (default <data>/mjcf/coman_scene.xml)
  --size WxH           window size in pixels (default 960x720)
  --screenshot FILE    draw the first state (of the log at --start, or from
                       the bus) into FILE (PNG) and exit
  --timeout S          --screenshot: wait this long for a state (default 5)
  --help               this text

)" + model::DataDirectoryLine();
}

}  // namespace wbc::viewer
