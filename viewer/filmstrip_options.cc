#include "viewer/filmstrip_options.h"

#include "model/command_line.h"
#include "model/data_path.h"
#include "viewer/pixel_size.h"

namespace wbc::viewer {
FilmstripOptions ParseFilmstripOptions(const std::vector<std::string>& args) {
  FilmstripOptions o;
  o.mjcf = model::DataPath("mjcf/coman_scene.xml");
  for (model::ArgumentCursor a(args); a.Next();) {
    const std::string& name = a.name();
    if (name == "--help" || name == "-h") {
      a.NoValue();
      o.help = true;
    } else if (name == "--out") {
      o.out = a.Value();
    } else if (name == "--video") {
      o.video = a.Value();
    } else if (name == "--frames") {
      const double n = a.Number(1, true);
      if (n != static_cast<int>(n) || n > 50) throw model::UsageError("--frames: expected 1 to 50");
      o.layout.frames = static_cast<int>(n);
    } else if (name == "--frame-size") {
      ParsePixelSize(name, a.Value(), 16, 4096, &o.layout.frame_width, &o.layout.frame_height);
    } else if (name == "--channel-prefix") {
      o.channel_prefix = a.Value();
    } else if (name == "--mjcf") {
      o.mjcf = a.Value();
    } else if (name.rfind("-", 0) == 0) {
      a.Unknown();
    } else {
      o.logs.push_back(name);
    }
  }
  if (o.help) return o;
  if (o.out.empty()) throw model::UsageError("--out FILE.png is required");
  if (o.logs.empty()) throw model::UsageError("no LCM log given");
  return o;
}

std::string FilmstripUsage() {
  return R"(usage: wbc-filmstrip --out FILE.png [options] RUN.lcmlog...

Draws the runs the LCM logs recorded as one picture: a row per log (named by
its file name), N frames per row at the same N times from t = 0 (the first
state the daemon answered) to the end of the longest run, from one fixed
camera. The robot is posed from the logged states (kinematics only: the
picture shows what was logged, no physics runs); the force/torque sensors'
forces are green arrows (a foot's from its centre of pressure), and a link
whose joint's measured torque passes 60 % of its limit in the torque
constraint turns towards orange, over the limit red. Needs OpenGL: on a
machine without a display run it under xvfb-run (Debian: xvfb, xauth,
libgl1-mesa-dri).

Exit status: 0 written; 2 bad usage or an unreadable log or model; 3 no
OpenGL (one line says why); 1 any other failure.

options:
  --out FILE.png       the picture (required)
  --frames N           frames per row, 1 to 50 (default 6)
  --video FILE.mp4     also a video at real (simulated) time, 30 frames per
                       second, the runs side by side, through ffmpeg (not
                       installed by scripts/setup: Debian's ffmpeg); without
                       ffmpeg one line says so and the picture is still drawn
  --frame-size WxH     pixels per frame (default 320x420)
  --channel-prefix P   the log's channel prefix (default WBC_)
  --mjcf FILE          the scene (default <data>/mjcf/coman_scene.xml)
  --help               this text

)" + model::DataDirectoryLine();
}

}  // namespace wbc::viewer
