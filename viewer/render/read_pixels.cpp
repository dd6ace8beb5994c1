#include "render/read_pixels.hpp"

#include <algorithm>
#include <vector>

#include "render/gl.hpp"

namespace gw::viewer {

image::RgbaImage read_pixels(int w, int h) {
  image::RgbaImage img(w, h);
  std::vector<std::uint8_t> rows(img.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y) {  // GL rows are bottom-up
    std::copy_n(&rows[static_cast<std::size_t>(h - 1 - y) * stride], stride,
                &img.pixels[static_cast<std::size_t>(y) * stride]);
  }
  for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;
  return img;
}

}  // namespace gw::viewer
