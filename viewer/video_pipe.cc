#include "viewer/video_pipe.h"

#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

namespace wbc::viewer {
namespace {

// Single-quoted for the shell.
std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

bool VideoPipe::Open(const std::string& path, int width, int height, int fps, std::string* error) {
  if (system("command -v ffmpeg > /dev/null 2>&1") != 0) {
    *error = "no video: ffmpeg is not installed (Debian: ffmpeg)";
    return false;
  }
  path_ = path;
  width_ = width;
  height_ = height;
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                          std::to_string(width) + "x" + std::to_string(height) + " -r " +
                          std::to_string(fps) + " -i - -pix_fmt yuv420p -c:v libx264 " + Quote(path);
  pipe_ = popen(cmd.c_str(), "w");
  if (pipe_ == nullptr) {
    *error = "no video: cannot start ffmpeg";
    return false;
  }
  return true;
}

void VideoPipe::Write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("VideoPipe::Write: frame size differs from the video's");
  if (fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size())
    throw std::runtime_error("ffmpeg stopped taking frames for " + path_);
}

bool VideoPipe::Close(std::string* error) {
  if (pipe_ == nullptr) return false;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  *error = "no video: ffmpeg failed writing " + path_;
  return false;
}

VideoPipe::~VideoPipe() {
  if (pipe_ != nullptr) pclose(pipe_);
}

}  // namespace wbc::viewer
