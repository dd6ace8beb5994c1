#include "map/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

double point_segment_distance2(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double f =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  const double ex = p.x - (a.x + f * dx), ey = p.y - (a.y + f * dy);
  return ex * ex + ey * ey;
}

double segment_distance2(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1) {
  return std::min({point_segment_distance2(a0, b0, b1), point_segment_distance2(a1, b0, b1),
                   point_segment_distance2(b0, a0, a1), point_segment_distance2(b1, a0, a1)});
}

double box_distance(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b) {
  if (quads_intersect(a, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j)
      best = std::min(best, segment_distance2(a[i], a[(i + 1) % 4], b[j], b[(j + 1) % 4]));
  }
  return std::sqrt(best);
}

bool segments_cross(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const auto side = [](const Point2& p, const Point2& q, const Point2& r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

namespace {
// Inside or on a convex quad of either winding.
bool in_quad(const std::array<Point2, 4>& q, const Point2& p) {
  bool pos = false, neg = false;
  for (std::size_t i = 0; i < 4; ++i) {
    const Point2 &a = q[i], &b = q[(i + 1) % 4];
    const double side = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    pos = pos || side > 0;
    neg = neg || side < 0;
  }
  return !(pos && neg);
}
}  // namespace

double box_segment_distance(const std::array<Point2, 4>& box, const Point2& a, const Point2& b) {
  if (in_quad(box, a) || in_quad(box, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    const Point2 &p = box[i], &q = box[(i + 1) % 4];
    if (segments_cross(p, q, a, b)) return 0.0;
    best = std::min(best, segment_distance2(p, q, a, b));
  }
  return std::sqrt(best);
}

}  // namespace gw::geom
