#include "gw/map/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace gw::map {

namespace {

constexpr double kMergeMetres = 1e-3;
constexpr std::size_t kChunkSegments = 8;

// Where on segment a→b the point nearest p lies, as a fraction in [0, 1].
double nearest_fraction(const Pose& a, const Pose& b, const Point2& p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  if (len2 <= 0) return 0.0;
  return std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
}

double wrap_to_pi(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

}  // namespace

Path::Path(std::vector<Pose> vertices) {
  for (const Pose& v : vertices) {
    if (!vertices_.empty() &&
        std::hypot(v.x - vertices_.back().x, v.y - vertices_.back().y) < kMergeMetres)
      continue;
    vertices_.push_back(v);
  }
  // np.unwrap: each heading within pi of the one before.
  for (std::size_t i = 1; i < vertices_.size(); ++i) {
    const double prev = vertices_[i - 1].yaw;
    vertices_[i].yaw = prev + wrap_to_pi(vertices_[i].yaw - prev);
  }
  progress_.resize(vertices_.size());
  for (std::size_t i = 1; i < vertices_.size(); ++i) {
    progress_[i] = progress_[i - 1] + std::hypot(vertices_[i].x - vertices_[i - 1].x,
                                                 vertices_[i].y - vertices_[i - 1].y);
  }
  for (std::size_t first = 0; first + 1 < vertices_.size(); first += kChunkSegments) {
    Chunk c{vertices_[first].x,
            vertices_[first].y,
            vertices_[first].x,
            vertices_[first].y,
            first,
            std::min(first + kChunkSegments, vertices_.size() - 1)};
    for (std::size_t i = first + 1; i <= c.end; ++i) {
      c.min_x = std::min(c.min_x, vertices_[i].x);
      c.max_x = std::max(c.max_x, vertices_[i].x);
      c.min_y = std::min(c.min_y, vertices_[i].y);
      c.max_y = std::max(c.max_y, vertices_[i].y);
    }
    chunks_.push_back(c);
  }
  for (std::size_t first = 0; first < chunks_.size(); first += kChunkSegments) {
    Chunk g = chunks_[first];
    g.first = first;
    g.end = std::min(first + kChunkSegments, chunks_.size());
    for (std::size_t i = first + 1; i < g.end; ++i) {
      g.min_x = std::min(g.min_x, chunks_[i].min_x);
      g.max_x = std::max(g.max_x, chunks_[i].max_x);
      g.min_y = std::min(g.min_y, chunks_[i].min_y);
      g.max_y = std::max(g.max_y, chunks_[i].max_y);
    }
    groups_.push_back(g);
  }
}

template <class Visit>
void Path::visit_segments(const Point2& p, double& bound, Visit visit) const {
  // The margin keeps a segment whose rounded nearest point falls a hair outside the box.
  const auto too_far = [&](const Chunk& c) {
    const double dx = std::max({c.min_x - p.x, 0.0, p.x - c.max_x});
    const double dy = std::max({c.min_y - p.y, 0.0, p.y - c.max_y});
    return (dx * dx + dy * dy) * (1 - 1e-12) > bound;
  };
  for (const Chunk& g : groups_) {
    if (too_far(g)) continue;
    for (std::size_t k = g.first; k < g.end; ++k) {
      const Chunk& c = chunks_[k];
      if (too_far(c)) continue;
      for (std::size_t i = c.first; i < c.end; ++i) visit(i);
    }
  }
}

Path Path::through(const std::vector<Point2>& points) {
  std::vector<Point2> kept;
  for (const Point2& p : points) {
    if (kept.empty() || std::hypot(p.x - kept.back().x, p.y - kept.back().y) >= kMergeMetres)
      kept.push_back(p);
  }
  const std::size_t n = kept.size();
  std::vector<Pose> poses(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t from = i + 1 < n ? i : (i > 0 ? i - 1 : i);
    const std::size_t to = i + 1 < n ? i + 1 : i;
    const double yaw = std::atan2(kept[to].y - kept[from].y, kept[to].x - kept[from].x);
    poses[i] = {kept[i].x, kept[i].y, yaw};
  }
  return Path(std::move(poses));
}

double Path::project(const Point2& p) const {
  if (vertices_.empty()) return 0.0;
  double best = std::numeric_limits<double>::infinity(), best_s = 0.0;
  visit_segments(p, best, [&](std::size_t i) {
    const double f = nearest_fraction(vertices_[i], vertices_[i + 1], p);
    const double x = vertices_[i].x + f * (vertices_[i + 1].x - vertices_[i].x);
    const double y = vertices_[i].y + f * (vertices_[i + 1].y - vertices_[i].y);
    const double d = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
    // The first of equally near points, as GEOS does.
    if (d < best) {
      best = d;
      best_s = progress_[i] + f * (progress_[i + 1] - progress_[i]);
    }
  });
  return best_s;
}

double Path::distance(const Point2& p) const {
  if (vertices_.empty()) return std::numeric_limits<double>::infinity();
  if (vertices_.size() == 1) return std::hypot(p.x - vertices_[0].x, p.y - vertices_[0].y);
  double best = std::numeric_limits<double>::infinity();
  visit_segments(p, best, [&](std::size_t i) {
    const double f = nearest_fraction(vertices_[i], vertices_[i + 1], p);
    const double x = vertices_[i].x + f * (vertices_[i + 1].x - vertices_[i].x);
    const double y = vertices_[i].y + f * (vertices_[i + 1].y - vertices_[i].y);
    best = std::min(best, (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y));
  });
  return std::sqrt(best);
}

Pose Path::at(double s) const {
  if (vertices_.empty()) return {};
  if (vertices_.size() == 1) return vertices_[0];
  s = std::clamp(s, 1e-5, length());
  const auto it = std::lower_bound(progress_.begin(), progress_.end(), s);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - progress_.begin()), 1,
                                                vertices_.size() - 1);
  const double span = progress_[i] - progress_[i - 1];
  const double f = span > 0 ? (s - progress_[i - 1]) / span : 0.0;
  const Pose &a = vertices_[i - 1], &b = vertices_[i];
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), wrap_to_pi(a.yaw + f * (b.yaw - a.yaw))};
}

std::vector<Point2> Path::between(double s0, double s1) const {
  s0 = std::clamp(s0, 0.0, length());
  s1 = std::clamp(s1, 0.0, length());
  std::vector<Point2> out;
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    if (progress_[i] >= s0 && progress_[i] <= s1) out.push_back({vertices_[i].x, vertices_[i].y});
  }
  if (out.size() > 1) return out;
  const Pose a = at(s0), b = at(s1);
  return {{a.x, a.y}, {b.x, b.y}};
}

Path Path::offset(double lateral) const {
  std::vector<Pose> moved(vertices_.size());
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const Pose& v = vertices_[i];
    const double theta = v.yaw + std::numbers::pi / 2;
    moved[i] = {v.x + std::cos(theta) * lateral, v.y + std::sin(theta) * lateral, v.yaw};
  }
  return Path(std::move(moved));
}

}  // namespace gw::map
