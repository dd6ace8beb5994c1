#pragma once

#include <cmath>

#include "gw/scene.hpp"

namespace gw::gen {

// Dividing by the exact inverse gives the double nearest to the decimal value, so the JSON
// holds short numbers such as 18.243 rather than 18.243000000000002.
inline double quantize(double v, double step) {
  const double inv = std::round(1.0 / step);
  return std::round(v * inv) / inv + 0.0;
}

inline Pose quantize(const Pose& p) {
  return {quantize(p.x, 1e-3), quantize(p.y, 1e-3), quantize(p.yaw, 1e-4)};
}

}  // namespace gw::gen
