#pragma once

// Boxes and segments without Boost.Geometry (core-internal): the exact tests the scorer and the
// closed loop ask many times a step. Defined in geometry.cpp.

#include <array>

#include "gw/scene.hpp"

namespace gw::geom {

// Whether two convex quadrilaterals share a point, boundary included (shapely's intersects), by
// separating axes: the scorer asks this of box pairs some 10^5 times a frame.
bool quads_intersect(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b);

double point_segment_distance2(const Point2& p, const Point2& a, const Point2& b);
// The squared distance between two segments that do not cross: an end point of one is nearest.
double segment_distance2(const Point2& a0, const Point2& a1, const Point2& b0, const Point2& b1);
// Whether segments a-b and c-d cross at a point inside both.
bool segments_cross(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
// Shapely's polygon distance for two boxes: 0 when they touch, else the nearest pair of edges
// (edges of disjoint boxes do not cross, so an end point of one of the pair is nearest).
double box_distance(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b);
// The distance from a box to a segment: 0 when they share a point.
double box_segment_distance(const std::array<Point2, 4>& box, const Point2& a, const Point2& b);
}  // namespace gw::geom
