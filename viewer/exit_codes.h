#pragma once
// The viewer programs' exit status when the machine has no OpenGL (no
// display, no driver): wbc-scenario reports it as "no picture", not as a
// failure (scenario/filmstrip_command.h). No includes: the runner uses it
// without linking the viewer.

namespace wbc::viewer {

inline constexpr int kExitNoOpenGl = 3;

}  // namespace wbc::viewer
