#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "gw/map/path.hpp"
#include "gw/scene.hpp"

namespace gw::map {

// Four corners of a box in NAVSIM's order (BBCoordsIndex): front left, rear left, rear right,
// front right.
using Quad = std::array<Point2, 4>;

// One lane of the map as the score uses it: its surface (the scene's polygon, else the ring
// between its boundaries; empty when it has neither), its centerline and whether it is on the
// route.
struct LaneShape {
  std::int64_t id = 0;
  std::size_t scene_index = 0;  // into Scene::lanes
  std::vector<Point2> surface;  // may be empty
  Path centerline;
  bool on_route = false;
  bool intersection = false;
  std::optional<double> speed_limit;
};

// The scene's version-2 map prepared for the queries of NAVSIM's scorer and PDM-Closed
// (PDMDrivableMap, navsim/planning/simulation/planner/pdm_planner/observation/
// pdm_occupancy_map.py). Polygons are Boost.Geometry polygons behind an R-tree; "in" is the
// strict interior, as shapely's contains.
//
// NAVSIM's route is a list of roadblocks whose lanes are all on-route. A scene's route is a list
// of lanes; the on-route lanes are those and every lane beside them in the same direction
// (LaneNeighbour::same_direction, transitively), the lanes of the same roadblock.
class RoadMap {
 public:
  explicit RoadMap(const Scene& scene);
  ~RoadMap();
  RoadMap(RoadMap&&) noexcept;
  RoadMap& operator=(RoadMap&&) noexcept;

  bool has_drivable_area() const;
  bool has_lane_surfaces() const;  // some lane has a surface
  bool has_route() const;          // a route of at least one lane

  // Inside some drivable-area polygon (road, intersection, car park).
  bool in_drivable_area(const Point2& p) const;
  // How far p lies outside the drivable area (0 inside).
  double distance_to_drivable_area(const Point2& p) const;
  // Inside some intersection polygon (SemanticMapLayer.INTERSECTION).
  bool in_intersection(const Point2& p) const;
  // Indices into lanes() of the lane surfaces containing p.
  void lanes_containing(const Point2& p, std::vector<int>& out) const;
  // Inside the surface of some on-route lane.
  bool in_route_lane(const Point2& p) const;
  // Whether the box touches lane `lane`'s surface (red lights).
  bool quad_intersects_lane(const Quad& quad, int lane) const;
  // Whether the box lies wholly inside lane `lane`'s surface.
  bool quad_within_lane(const Quad& quad, int lane) const;

  const std::vector<LaneShape>& lanes() const;
  int lane_index(std::int64_t id) const;  // -1: no such lane

  // NAVSIM's _get_starting_lane: among on-route lanes whose surface contains the rear axle, the
  // one whose nearest centerline vertex heads closest to the ego's heading; else the on-route
  // lane whose surface contains the box centre or, failing that, lies nearest the box. -1 when
  // there is no on-route lane.
  int starting_lane(const Pose& rear_axle, const Point2& centre, const Quad& footprint) const;
  // The centerline from lane `start` on (AbstractPDMPlanner._get_discrete_centerline): the lanes'
  // centerlines joined, following successors that are on-route, the route's own lanes first, at
  // most 30 lanes.
  Path route_centerline(int start) const;

 private:
  struct Geometry;
  std::unique_ptr<Geometry> g_;
};

}  // namespace gw::map
