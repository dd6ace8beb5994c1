#pragma once

#include "gw/scene.hpp"

namespace gw {

// A rectangle in the ground plane: centre, heading, full length along the heading and width.
struct OrientedBox {
  double x = 0, y = 0, yaw = 0;
  double length = 0, width = 0;
};

OrientedBox box_of(const Pose& pose, const BoxSize& size);

// Separating-axis test; touching edges count as overlapping.
bool boxes_overlap(const OrientedBox& a, const OrientedBox& b);
// How far the boxes interpenetrate: the smallest overlap of their projections over the four
// separating axes (metres; the distance one box must move to free the other). Negative when they
// are apart (then minus the gap along the most separating of those axes), 0 when touching.
double overlap_depth(const OrientedBox& a, const OrientedBox& b);

}  // namespace gw
