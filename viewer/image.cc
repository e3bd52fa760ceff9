#include "viewer/image.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <png.h>

namespace wbc::viewer {

Image::Image(int w, int h, std::array<unsigned char, 3> fill) : width(w), height(h) {
  rgb.resize(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < rgb.size(); i += 3) std::copy(fill.begin(), fill.end(), rgb.begin() + i);
}

void Image::Paste(const Image& tile, int x, int y) {
  const int x0 = std::max(0, x), x1 = std::min(width, x + tile.width);
  if (x1 <= x0) return;
  for (int row = std::max(0, y); row < std::min(height, y + tile.height); ++row) {
    std::memcpy(&rgb[3 * (static_cast<size_t>(row) * width + x0)],
                tile.Pixel(x0 - x, row - y), 3 * static_cast<size_t>(x1 - x0));
  }
}

void WritePng(const Image& image, const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = image.width;
  png.height = image.height;
  png.format = PNG_FORMAT_RGB;
  if (png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr) == 0)
    throw std::runtime_error("cannot write " + path + ": " + png.message);
}

Image ReadPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0)
    throw std::runtime_error("cannot read " + path + ": " + png.message);
  png.format = PNG_FORMAT_RGB;
  Image image(png.width, png.height, {0, 0, 0});
  if (png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr) == 0)
    throw std::runtime_error("cannot read " + path + ": " + png.message);
  return image;
}

}  // namespace wbc::viewer
