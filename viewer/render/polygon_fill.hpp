#pragma once

#include <Eigen/Core>
#include <vector>

namespace gw::viewer {

// Triangles that fill a simple polygon (ear clipping), three points each, for drawing a drivable
// area or a lane surface; either winding. A ring that is not simple gets the triangles found
// before no ear is left (drawing only: the map's geometry is Boost.Geometry's, core/src/map).
std::vector<Eigen::Vector2f> fill_triangles(std::vector<Eigen::Vector2f> ring);

}  // namespace gw::viewer
