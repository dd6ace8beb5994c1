#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "gw/image/rgba_image.hpp"
#include "gw/load_error.hpp"

namespace gw::image {

void write_png(const std::string& path, const RgbaImage& img) {
  const std::string tmp = path + ".tmp";
  if (!stbi_write_png(tmp.c_str(), img.width, img.height, 4, img.pixels.data(), img.width * 4)) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write PNG");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write PNG: " + ec.message());
  }
}

RgbaImage read_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) {
    throw LoadError(path, "png", std::string("cannot read image: ") + stbi_failure_reason());
  }
  RgbaImage img(w, h);
  std::copy(data, data + img.pixels.size(), img.pixels.begin());
  stbi_image_free(data);
  return img;
}

}  // namespace gw::image
