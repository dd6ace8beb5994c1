#include "path.hpp"

#include <algorithm>
#include <cmath>

namespace gw::gen {

double wrap_angle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

Path::Path(std::vector<Point2> points) : pts_(std::move(points)) {
  const std::size_t n = pts_.size();
  s_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    s_[i] = s_[i - 1] + std::hypot(pts_[i].x - pts_[i - 1].x, pts_[i].y - pts_[i - 1].y);
  }
  std::vector<double> seg(n > 1 ? n - 1 : 0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    seg[i] = std::atan2(pts_[i + 1].y - pts_[i].y, pts_[i + 1].x - pts_[i].x);
  }
  heading_.assign(n, 0.0);
  curvature_.assign(n, 0.0);
  for (std::size_t i = 0; i < n && !seg.empty(); ++i) {
    if (i == 0) {
      heading_[i] = seg.front();
    } else if (i == n - 1) {
      heading_[i] = seg.back();
    } else {
      const double turn = wrap_angle(seg[i] - seg[i - 1]);
      heading_[i] = seg[i - 1] + 0.5 * turn;
      const double ds = 0.5 * (s_[i + 1] - s_[i - 1]);
      curvature_[i] = ds > 1e-9 ? turn / ds : 0.0;
    }
  }
}

std::size_t Path::segment_at(double s) const {
  auto it = std::upper_bound(s_.begin(), s_.end(), s);
  std::size_t i = it == s_.begin() ? 0 : static_cast<std::size_t>(it - s_.begin()) - 1;
  return std::min(i, s_.size() - 2);
}

Pose Path::pose_at(double s, double lateral) const {
  double x, y, h;
  if (s <= 0) {
    h = heading_.front();
    x = pts_.front().x + s * std::cos(h);
    y = pts_.front().y + s * std::sin(h);
  } else if (s >= length()) {
    h = heading_.back();
    x = pts_.back().x + (s - length()) * std::cos(h);
    y = pts_.back().y + (s - length()) * std::sin(h);
  } else {
    const std::size_t i = segment_at(s);
    const double len = s_[i + 1] - s_[i];
    const double u = len > 1e-12 ? (s - s_[i]) / len : 0.0;
    x = pts_[i].x + u * (pts_[i + 1].x - pts_[i].x);
    y = pts_[i].y + u * (pts_[i + 1].y - pts_[i].y);
    h = heading_[i] + u * wrap_angle(heading_[i + 1] - heading_[i]);
  }
  return {x - lateral * std::sin(h), y + lateral * std::cos(h), wrap_angle(h)};
}

double Path::curvature_at(double s) const {
  if (s <= 0 || s >= length()) return 0.0;
  const std::size_t i = segment_at(s);
  const double len = s_[i + 1] - s_[i];
  const double u = len > 1e-12 ? (s - s_[i]) / len : 0.0;
  return curvature_[i] + u * (curvature_[i + 1] - curvature_[i]);
}

std::optional<Projection> Path::project(Point2 p, double s_min, double s_max) const {
  if (pts_.size() < 2) return std::nullopt;
  s_min = std::max(s_min, 0.0);
  s_max = std::min(s_max, length());
  if (s_min > s_max) return std::nullopt;
  std::size_t i0 = segment_at(s_min);
  const std::size_t i1 = segment_at(s_max);
  std::optional<Projection> best;
  double best_d2 = 0;
  for (std::size_t i = i0; i <= i1; ++i) {
    const Point2& a = pts_[i];
    const Point2& b = pts_[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    if (len2 < 1e-12) continue;
    double u = ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2;
    u = std::clamp(u, 0.0, 1.0);
    const double cx = a.x + u * dx, cy = a.y + u * dy;
    const double d2 = (p.x - cx) * (p.x - cx) + (p.y - cy) * (p.y - cy);
    if (!best || d2 < best_d2) {
      const double len = std::sqrt(len2);
      const double cross = (dx * (p.y - a.y) - dy * (p.x - a.x)) / len;
      best = Projection{s_[i] + u * len, cross};
      best_d2 = d2;
    }
  }
  return best;
}

std::vector<Point2> Path::offset_points(double lateral, double s0, double s1, double step) const {
  std::vector<Point2> out;
  s0 = std::max(0.0, s0);
  s1 = std::min(length(), s1);
  if (s1 <= s0) return out;
  const int n = std::max(1, static_cast<int>(std::ceil((s1 - s0) / step)));
  for (int k = 0; k <= n; ++k) {
    const Pose p = pose_at(s0 + (s1 - s0) * k / n, lateral);
    out.push_back({p.x, p.y});
  }
  return out;
}

PathBuilder::PathBuilder(double x, double y, double heading, double step)
    : x_(x), y_(y), heading_(heading), step_(step) {
  pts_.push_back({x, y});
}

PathBuilder& PathBuilder::straight(double length) {
  const int n = std::max(1, static_cast<int>(std::ceil(length / step_)));
  const double x0 = x_, y0 = y_;
  for (int k = 1; k <= n; ++k) {
    const double d = length * k / n;
    pts_.push_back({x0 + d * std::cos(heading_), y0 + d * std::sin(heading_)});
  }
  x_ = pts_.back().x;
  y_ = pts_.back().y;
  return *this;
}

PathBuilder& PathBuilder::arc(double radius, double angle) {
  const double sign = angle >= 0 ? 1.0 : -1.0;
  const double cx = x_ - sign * radius * std::sin(heading_);
  const double cy = y_ + sign * radius * std::cos(heading_);
  const double arc_len = radius * std::fabs(angle);
  const int n = std::max(2, static_cast<int>(std::ceil(arc_len / step_)));
  const double start = heading_ - sign * M_PI / 2;
  for (int k = 1; k <= n; ++k) {
    const double phi = start + angle * k / n;
    pts_.push_back({cx + radius * std::cos(phi), cy + radius * std::sin(phi)});
  }
  heading_ = wrap_angle(heading_ + angle);
  x_ = pts_.back().x;
  y_ = pts_.back().y;
  return *this;
}

PathBuilder& PathBuilder::blend_to(double x, double y, double heading) {
  const double dist = std::hypot(x - x_, y - y_);
  const double t0x = dist * std::cos(heading_), t0y = dist * std::sin(heading_);
  const double t1x = dist * std::cos(heading), t1y = dist * std::sin(heading);
  const int n = std::max(2, static_cast<int>(std::ceil(dist / step_)));
  const double x0 = x_, y0 = y_;
  for (int k = 1; k <= n; ++k) {
    const double u = static_cast<double>(k) / n;
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
    const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    pts_.push_back(
        {h00 * x0 + h10 * t0x + h01 * x + h11 * t1x, h00 * y0 + h10 * t0y + h01 * y + h11 * t1y});
  }
  x_ = x;
  y_ = y;
  heading_ = heading;
  return *this;
}

}  // namespace gw::gen
