#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gw/scene.hpp"

namespace gw::import {

// One lanelet as the CommonRoad reader found it: bounds, references and the speed limit of its
// traffic signs.
struct CrLanelet {
  std::int64_t id = 0;
  std::vector<Point2> left, right, centre;
  std::vector<std::int64_t> successors, predecessors;
  struct Adjacent {
    std::int64_t ref = 0;
    bool same_direction = true;
  };
  std::optional<Adjacent> left_adjacent, right_adjacent;
  std::optional<double> speed_limit;  // m/s
  std::vector<std::int64_t> lights;   // traffic lights it or its stop line refers to
};

// Where the planning problem wants the ego: lanelets named by the goal, or a point of its shape.
struct CrGoal {
  std::vector<std::int64_t> lanelets;
  std::optional<Point2> point;
};

// The version-2 map of a CommonRoad scenario: every lanelet a lane (its bounds and polygon,
// successors, predecessors, adjacency with direction, the speed limit), every lanelet's polygon a
// drivable area, lanelets an <intersection> leads into marked as in the intersection. The route:
// the shortest lanelet path (successors, and adjacent lanelets of the same direction) from the
// ego's first lanelet to the goal's; without a usable goal, the lanelets the logged ego drives
// through. Returns the report line.
std::string add_commonroad_road(Scene& scene, const std::vector<CrLanelet>& lanelets,
                                const std::vector<std::int64_t>& intersection_lanelets,
                                const CrGoal& goal);

}  // namespace gw::import
