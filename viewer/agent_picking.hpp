#pragma once

#include <cstdint>
#include <optional>
#include <set>

#include "gw/scene.hpp"
#include "render/camera.hpp"

namespace gw::viewer {

// The agent of `frame` nearest to a pixel of a picture of `width` x `height` through `camera`,
// within `reach` pixels of its centre.
std::optional<std::int64_t> agent_at(const Frame& frame, const Camera& camera, int width,
                                     int height, float x, float y, float reach);
// Every agent whose centre is inside the pixel rectangle spanned by two corners (a lasso).
std::set<std::int64_t> agents_in_rect(const Frame& frame, const Camera& camera, int width,
                                      int height, float x0, float y0, float x1, float y1);

}  // namespace gw::viewer
