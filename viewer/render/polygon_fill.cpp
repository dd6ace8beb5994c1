#include "render/polygon_fill.hpp"

#include <algorithm>
#include <cstddef>

namespace gw::viewer {

namespace {

using V2 = Eigen::Vector2f;

float cross(const V2& o, const V2& a, const V2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool inside_triangle(const V2& p, const V2& a, const V2& b, const V2& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

std::vector<V2> fill_triangles(std::vector<V2> ring) {
  std::vector<V2> out;
  if (ring.size() < 3) return out;
  double area2 = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const V2& a = ring[i];
    const V2& b = ring[(i + 1) % ring.size()];
    area2 += static_cast<double>(a.x()) * b.y() - static_cast<double>(b.x()) * a.y();
  }
  if (area2 < 0) std::reverse(ring.begin(), ring.end());
  std::vector<std::size_t> left(ring.size());
  for (std::size_t i = 0; i < left.size(); ++i) left[i] = i;
  std::size_t misses = 0, i = 0;
  while (left.size() > 3 && misses < left.size()) {
    const std::size_t n = left.size();
    const V2& a = ring[left[(i + n - 1) % n]];
    const V2& b = ring[left[i % n]];
    const V2& c = ring[left[(i + 1) % n]];
    bool ear = cross(a, b, c) > 0;
    for (std::size_t j = 0; ear && j < n; ++j) {
      const V2& p = ring[left[j]];
      if (&p == &a || &p == &b || &p == &c) continue;
      if (inside_triangle(p, a, b, c)) ear = false;
    }
    if (ear) {
      out.insert(out.end(), {a, b, c});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(i % n));
      misses = 0;
    } else {
      ++misses;
      ++i;
    }
    i %= left.size();
  }
  if (left.size() == 3) out.insert(out.end(), {ring[left[0]], ring[left[1]], ring[left[2]]});
  return out;
}

}  // namespace gw::viewer
