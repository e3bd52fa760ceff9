#pragma once
// A picture's size on the command line: "WIDTHxHEIGHT" in pixels.

#include <cstdio>
#include <string>

#include "model/command_line.h"

namespace wbc::viewer {

// Throws model::UsageError naming `option` unless text is WxH with both in
// [min, max].
inline void ParsePixelSize(const std::string& option, const std::string& text, int min, int max, int* width,
                           int* height) {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < min || h < min || w > max || h > max)
    throw model::UsageError(option + ": expected WIDTHxHEIGHT in pixels (" + std::to_string(min) + " to " +
                            std::to_string(max) + "), got '" + text + "'");
  *width = w;
  *height = h;
}

}  // namespace wbc::viewer
