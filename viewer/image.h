#pragma once
// An 8-bit RGB picture, rows top to bottom, and the PNG file it is saved as.

#include <array>
#include <string>
#include <vector>

namespace wbc::viewer {

struct Image {
  Image() = default;
  Image(int w, int h, std::array<unsigned char, 3> fill);

  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3

  // Copies `tile` with its top left corner at (x, y), clipped to this image.
  void Paste(const Image& tile, int x, int y);
  const unsigned char* Pixel(int x, int y) const { return &rgb[3 * (y * width + x)]; }
};

// Writes `image` as an 8-bit RGB PNG; throws std::runtime_error saying why
// it could not.
void WritePng(const Image& image, const std::string& path);

// Reads an 8-bit RGB or RGBA PNG (alpha dropped); throws
// std::runtime_error. For tests and tools that check a picture.
Image ReadPng(const std::string& path);

}  // namespace wbc::viewer
