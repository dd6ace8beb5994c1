#include "gw/oriented_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gw {

OrientedBox box_of(const Pose& pose, const BoxSize& size) {
  return {pose.x, pose.y, pose.yaw, size.length, size.width};
}

namespace {

// Half extent of box `b` projected on the unit axis (ax, ay).
double half_extent(const OrientedBox& b, double ax, double ay) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  return 0.5 * b.length * std::fabs(c * ax + s * ay) + 0.5 * b.width * std::fabs(-s * ax + c * ay);
}

}  // namespace

bool boxes_overlap(const OrientedBox& a, const OrientedBox& b) {
  // Boxes farther apart than their half diagonals cannot touch: most pairs, without the
  // trigonometry.
  const double reach = 0.5 * (std::hypot(a.length, a.width) + std::hypot(b.length, b.width));
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (dx * dx + dy * dy > reach * reach) return false;
  return overlap_depth(a, b) >= 0;
}

double overlap_depth(const OrientedBox& a, const OrientedBox& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  double depth = std::numeric_limits<double>::infinity();
  for (const OrientedBox* box : {&a, &b}) {
    const double c = std::cos(box->yaw), s = std::sin(box->yaw);
    for (const auto& [ax, ay] : {std::pair{c, s}, std::pair{-s, c}}) {
      const double distance = std::fabs(dx * ax + dy * ay);
      depth = std::min(depth, half_extent(a, ax, ay) + half_extent(b, ax, ay) - distance);
    }
  }
  return depth;
}

}  // namespace gw
