#pragma once

#include <vector>

#include "gw/scene.hpp"

namespace gw::map {

// A polyline with a heading at each vertex, parametrised by arc length: NAVSIM's PDMPath
// (navsim/planning/simulation/planner/pdm_planner/utils/pdm_path.py). Headings are unwrapped
// along the path so that interpolation between vertices turns the short way.
class Path {
 public:
  Path() = default;
  // Consecutive vertices closer than 1 mm are merged (a zero-length segment has no direction).
  explicit Path(std::vector<Pose> vertices);
  // Headings from the segments: each vertex takes its outgoing segment's, the last its incoming.
  static Path through(const std::vector<Point2>& points);

  bool empty() const { return vertices_.size() < 2; }
  double length() const { return progress_.empty() ? 0.0 : progress_.back(); }
  const std::vector<Pose>& vertices() const { return vertices_; }
  const std::vector<double>& progress() const { return progress_; }

  // Arc length of the point of the path nearest `p` (shapely's LineString.project).
  double project(const Point2& p) const;
  // Distance from `p` to the path (shapely's LineString.distance).
  double distance(const Point2& p) const;
  // The pose at arc length `s`, clipped to [1e-5, length] as PDMPath.interpolate does; the heading
  // in (-pi, pi].
  Pose at(double s) const;
  // The vertices with arc length in [s0, s1] (PDMPath.substring's fast path), else the two
  // interpolated end points.
  std::vector<Point2> between(double s0, double s1) const;
  // The path moved sideways by `lateral` metres (left positive) at every vertex, headings kept
  // (pdm_geometry_utils.parallel_discrete_path).
  Path offset(double lateral) const;

 private:
  // The segments nearest-first candidates: visits segment i unless its chunk's box proves it
  // farther than `bound` (a squared distance the visitor lowers).
  template <class Visit>
  void visit_segments(const Point2& p, double& bound, Visit visit) const;

  // Runs of segments with their bounding box: a query skips a run its box proves too far, so a
  // route of a kilometre costs about as much as its nearby part.
  // Groups of chunks likewise: two levels keep a query on a route of thousands of vertices short.
  struct Chunk {
    double min_x, min_y, max_x, max_y;
    std::size_t first, end;  // segments [first, end), or chunks in a group
  };
  std::vector<Pose> vertices_;    // headings unwrapped
  std::vector<double> progress_;  // cumulative arc length at each vertex
  std::vector<Chunk> chunks_, groups_;
};

}  // namespace gw::map
