#include "map/geometry.hpp"

namespace gw::geom {

namespace {

template <class Points>
BPolygon make_polygon(const Points& ring) {
  BPolygon poly;
  for (const Point2& p : ring) bg::append(poly.outer(), to_bpoint(p));
  bg::correct(poly);  // closes the ring and orders it clockwise
  return poly;
}

}  // namespace

BPolygon polygon_of(const std::vector<Point2>& ring) {
  return make_polygon(ring);
}

}  // namespace gw::geom

namespace gw::geom {

namespace {

// Whether an edge of `a` separates the two: every point of `b` strictly outside it.
bool separated_by_an_edge_of(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b) {
  // The winding of `a` decides which side is outside.
  const double area2 =
      (a[1].x - a[0].x) * (a[2].y - a[0].y) - (a[1].y - a[0].y) * (a[2].x - a[0].x);
  const double sign = area2 >= 0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Point2& p = a[i];
    const Point2& q = a[(i + 1) % 4];
    const double ex = q.x - p.x, ey = q.y - p.y;
    bool all_outside = true;
    for (const Point2& c : b) {
      if (sign * (ex * (c.y - p.y) - ey * (c.x - p.x)) >= 0) {
        all_outside = false;
        break;
      }
    }
    if (all_outside) return true;
  }
  return false;
}

}  // namespace

bool quads_intersect(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b) {
  return !separated_by_an_edge_of(a, b) && !separated_by_an_edge_of(b, a);
}

QuadRing ring_of(const std::array<Point2, 4>& quad) {
  QuadRing r;
  for (std::size_t i = 0; i < 4; ++i) r.points[i] = to_bpoint(quad[i]);
  r.points[4] = r.points[0];
  return r;
}

}  // namespace gw::geom
