#pragma once

#include <optional>
#include <vector>

#include "gw/scene.hpp"
#include "path.hpp"

namespace gw::gen {

// Version 2's map: where the ego may drive, the lane graph and the ego's route.
struct RoadGraph {
  std::vector<DrivableArea> drivable_area;
  std::vector<Lane> lanes;
  std::vector<std::int64_t> route;
};

// Collects map elements with sequential ids, with helpers that derive them from a lane path, and
// the lane graph (lane ids from kFirstLaneId, apart from the elements').
class MapBuilder {
 public:
  static constexpr double kMaxPieceLength = 40.0;

  void add(MapElementType type, std::vector<Point2> points);
  void centerline(const Path& p, double lateral, double s0, double s1);
  void divider(const Path& p, double lateral, double s0, double s1);
  void boundary(const Path& p, double lateral, double s0, double s1);
  // Crosswalk across a path at arc length s, `width` metres wide, from lateral `left` to `right`.
  void crosswalk(const Path& p, double s, double width, double left, double right);
  // Returns the stop line's id (for the signal that controls it).
  std::int64_t stop_line(const Path& p, double s, double left, double right);
  std::vector<MapElement> take() { return std::move(elements_); }

  static constexpr std::int64_t kFirstLaneId = 10000;
  // A lane along `p` at `lateral` over [s0, s1], `width` wide: centerline and both boundaries.
  std::int64_t lane(const Path& p, double lateral, double s0, double s1, double width,
                    std::optional<double> speed_limit, bool intersection = false);
  // A lane through given centerline points (connectors), `width` wide.
  std::int64_t lane_through(const std::vector<Point2>& centerline, double width,
                            std::optional<double> speed_limit, bool intersection);
  void connect(std::int64_t from, std::int64_t to);
  // `left` lies to the left of `right` (as `right`'s driver sees it); opposite-direction lanes
  // are each other's left neighbour.
  void beside(std::int64_t left, std::int64_t right);
  void opposite(std::int64_t a, std::int64_t b);
  void area(AreaKind kind, std::vector<Point2> polygon);
  // The road surface along `p` between laterals `right` and `left` over [s0, s1].
  void road_area(const Path& p, double right, double left, double s0, double s1,
                 AreaKind kind = AreaKind::Road);
  void route(std::vector<std::int64_t> lanes) { graph_.route = std::move(lanes); }
  RoadGraph take_graph() { return std::move(graph_); }

 private:
  Lane& lane_by_id(std::int64_t id);
  std::vector<MapElement> elements_;
  RoadGraph graph_;
};

}  // namespace gw::gen
