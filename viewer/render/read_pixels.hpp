#pragma once

#include "gw/image/rgba_image.hpp"

namespace gw::viewer {

// The bound read framebuffer's w x h pixels as an opaque image, rows top to bottom.
image::RgbaImage read_pixels(int w, int h);

}  // namespace gw::viewer
