#pragma once

#include <optional>
#include <vector>

#include "gw/scene.hpp"

namespace gw::gen {

struct Projection {
  double s;        // arc length of the closest point
  double lateral;  // signed distance, positive to the left of the direction of travel
};

// A polyline parameterised by arc length with a continuous heading (interpolated between
// vertices), so poses and parallel offsets are smooth. Beyond its ends it extends straight.
class Path {
 public:
  Path() = default;
  explicit Path(std::vector<Point2> points);

  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  Pose pose_at(double s, double lateral = 0.0) const;
  double curvature_at(double s) const;
  // Closest point with arc length in [s_min, s_max]; nullopt when that window misses the path.
  std::optional<Projection> project(Point2 p, double s_min, double s_max) const;
  std::vector<Point2> offset_points(double lateral, double s0, double s1, double step = 2.0) const;
  const std::vector<Point2>& points() const { return pts_; }

 private:
  std::size_t segment_at(double s) const;
  std::vector<Point2> pts_;
  std::vector<double> s_;
  std::vector<double> heading_;    // per vertex, averaged over the adjacent segments
  std::vector<double> curvature_;  // per vertex
};

// Builds a path from straight and circular pieces, sampled every `step` metres.
class PathBuilder {
 public:
  PathBuilder(double x, double y, double heading, double step = 1.0);
  PathBuilder& straight(double length);
  PathBuilder& arc(double radius, double angle);  // angle > 0 turns left
  // Cubic Hermite blend to a target pose (smooth lane-to-lane connector).
  PathBuilder& blend_to(double x, double y, double heading);
  Pose end() const { return {x_, y_, heading_}; }
  Path build() const { return Path(pts_); }
  const std::vector<Point2>& points() const { return pts_; }

 private:
  double x_, y_, heading_, step_;
  std::vector<Point2> pts_;
};

double wrap_angle(double a);

}  // namespace gw::gen
