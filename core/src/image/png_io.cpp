#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "gw/image/rgba_image.hpp"
#include "gw/input_file.hpp"
#include "gw/load_error.hpp"
#include "gw/output_file.hpp"

namespace gw::image {

void write_png(const std::string& path, const RgbaImage& img) {
  std::string bytes;
  const auto append = [](void* out, void* data, int size) {
    static_cast<std::string*>(out)->append(static_cast<const char*>(data),
                                           static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &bytes, img.width, img.height, 4, img.pixels.data(),
                              img.width * 4)) {
    throw std::runtime_error(path + ": cannot encode PNG");
  }
  write_file_atomically(path, bytes);
}

static RgbaImage decode_png_file(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  const auto file = FileBytes::read(path, kMaxBinaryFileBytes);
  if (file->size() > static_cast<std::size_t>(INT32_MAX)) {
    throw LoadError(path, "png", "too large for an image");
  }
  unsigned char* data =
      stbi_load_from_memory(file->data(), static_cast<int>(file->size()), &w, &h, &channels, 4);
  if (!data) {
    throw LoadError(path, "png", std::string("cannot read image: ") + stbi_failure_reason());
  }
  RgbaImage img(w, h);
  std::copy(data, data + img.pixels.size(), img.pixels.begin());
  stbi_image_free(data);
  return img;
}

RgbaImage read_png(const std::string& path) {
  return reading_file(path, [&] { return decode_png_file(path); });
}

}  // namespace gw::image
