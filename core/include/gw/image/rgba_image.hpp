#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gw::image {

// 8-bit RGBA pixels, rows top to bottom.
struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4

  RgbaImage() = default;
  RgbaImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, 0) {}
  std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

// Writes a PNG through a temporary file renamed into place; throws std::runtime_error naming the
// file on failure.
void write_png(const std::string& path, const RgbaImage& img);
// Reads any PNG as RGBA; throws LoadError(path, "png", ...) when it cannot.
RgbaImage read_png(const std::string& path);

}  // namespace gw::image
