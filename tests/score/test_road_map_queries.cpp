// RoadMap's point queries (a coverage grid in front of Boost.Geometry) give exactly the answers of
// a plain ray-casting test, on concave, overlapping and fine-grained polygons.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gw/map/road_map.hpp"
#include "gw/scene.hpp"

namespace gw {
namespace {

bool strictly_inside(const std::vector<Point2>& ring, const Point2& p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 &a = ring[i], &b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double distance_to_edges(const std::vector<Point2>& ring, const Point2& p) {
  double best = 1e300;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 &a = ring[j], &b = ring[i];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t =
        std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
  }
  return best;
}

TEST(RoadMapQueries, TheGridAnswersWhatThePolygonsSay) {
  Scene s;
  s.name = "queries";
  // An L, a square overlapping it, a thin sliver and a wiggly ring (many short edges).
  std::vector<std::vector<Point2>> rings = {
      {{0, 0}, {30, 0}, {30, 8}, {8, 8}, {8, 30}, {0, 30}},
      {{20, 4}, {40, 4}, {40, 20}, {20, 20}},
      {{-10, -5}, {50, -5}, {50, -4.7}, {-10, -4.7}},
  };
  std::vector<Point2> wiggle;
  for (int i = 0; i < 200; ++i) {
    const double a = 2 * M_PI * i / 200;
    const double r = 9 + 1.5 * std::sin(7 * a);
    wiggle.push_back({25 + r * std::cos(a), 35 + r * std::sin(a)});
  }
  rings.push_back(wiggle);
  for (std::size_t i = 0; i < rings.size(); ++i)
    s.drivable_area.push_back(
        {static_cast<std::int64_t>(i), i == 1 ? AreaKind::Intersection : AreaKind::Road, rings[i]});
  const map::RoadMap m(s);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-15, 55), y(-10, 50);
  int checked = 0, inside = 0;
  for (int n = 0; n < 200000; ++n) {
    const Point2 p{x(rng), y(rng)};
    bool near_edge = false, expected = false, in_square = false;
    for (std::size_t i = 0; i < rings.size(); ++i) {
      near_edge = near_edge || distance_to_edges(rings[i], p) < 1e-7;
      const bool in = strictly_inside(rings[i], p);
      expected = expected || in;
      if (i == 1) in_square = in;
    }
    if (near_edge) continue;  // on a boundary the two tests may round apart
    ++checked;
    inside += expected;
    ASSERT_EQ(m.in_drivable_area(p), expected) << p.x << ", " << p.y;
    ASSERT_EQ(m.in_intersection(p), in_square) << p.x << ", " << p.y;
  }
  EXPECT_GT(checked, 199000);
  EXPECT_GT(inside, 40000);
}

}  // namespace
}  // namespace gw
