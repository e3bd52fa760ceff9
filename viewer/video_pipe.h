#pragma once
// An MP4 file written by ffmpeg (Debian: ffmpeg, not installed by
// scripts/setup: the video is optional): frames of one size piped to it raw,
// encoded H.264 at a fixed frame rate.

#include <cstdio>
#include <string>

#include "viewer/image.h"

namespace wbc::viewer {

class VideoPipe {
 public:
  // Starts ffmpeg for width x height frames (even numbers) at fps. Returns
  // false and sets *error to one line when ffmpeg is not installed or does
  // not start.
  bool Open(const std::string& path, int width, int height, int fps, std::string* error);
  // Throws std::runtime_error when ffmpeg stopped taking frames.
  void Write(const Image& frame);
  // Ends the file; false (and *error) when ffmpeg failed.
  bool Close(std::string* error);
  ~VideoPipe();

 private:
  FILE* pipe_ = nullptr;
  std::string path_;
  int width_ = 0, height_ = 0;
};

}  // namespace wbc::viewer
