#pragma once

#include "map/box_geometry.hpp"

// Boost.Geometry types for the map and the driving score (core-internal: public headers speak
// gw::Point2).

#include <array>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <vector>

#include "gw/scene.hpp"

namespace gw::geom {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;  // clockwise, closed (Boost's default)
using BBox = bg::model::box<BPoint>;
using BSegment = bg::model::segment<BPoint>;

inline BPoint to_bpoint(const Point2& p) {
  return {p.x, p.y};
}

// A valid polygon from a ring whose last point need not repeat the first, in any orientation.
BPolygon polygon_of(const std::vector<Point2>& ring);

}  // namespace gw::geom

// A box as a closed, counter-clockwise ring without heap storage (corners in NAVSIM's order
// front left, rear left, rear right, front right run counter-clockwise).
namespace gw::geom {
struct QuadRing {
  std::array<BPoint, 5> points;
  using value_type = BPoint;
  using iterator = std::array<BPoint, 5>::iterator;
  using const_iterator = std::array<BPoint, 5>::const_iterator;
  iterator begin() { return points.begin(); }
  iterator end() { return points.end(); }
  const_iterator begin() const { return points.begin(); }
  const_iterator end() const { return points.end(); }
  std::size_t size() const { return points.size(); }
};
QuadRing ring_of(const std::array<Point2, 4>& quad);

}  // namespace gw::geom

namespace boost::geometry::traits {
template <>
struct tag<gw::geom::QuadRing> {
  using type = ring_tag;
};
template <>
struct point_order<gw::geom::QuadRing> {
  static const order_selector value = counterclockwise;
};
template <>
struct closure<gw::geom::QuadRing> {
  static const closure_selector value = closed;
};
}  // namespace boost::geometry::traits
