#include "import/commonroad_road.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>

#include "map/geometry.hpp"

namespace gw::import {

namespace {

constexpr std::int64_t kLaneIdOffset = 1'000'000;
constexpr double kRouteHeading = 1.0;  // rad: a lanelet heading further from the ego's is not its

double heading_near(const std::vector<Point2>& line, const Point2& p) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double d = std::hypot(line[i].x - p.x, line[i].y - p.y);
    if (d < best_d) best_d = d, best = i;
  }
  return std::atan2(line[best + 1].y - line[best].y, line[best + 1].x - line[best].x);
}

double angle_between(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * M_PI));
}

class LaneletIndex {
 public:
  explicit LaneletIndex(const std::vector<CrLanelet>& lanelets) : lanelets_(lanelets) {
    for (const CrLanelet& l : lanelets) {
      std::vector<Point2> ring = l.left;
      ring.insert(ring.end(), l.right.rbegin(), l.right.rend());
      polygons_.push_back(geom::polygon_of(ring));
      index_[l.id] = polygons_.size() - 1;
    }
  }

  // The lanelet holding p whose direction is nearest `heading` (any direction when unset).
  std::optional<std::int64_t> at(const Point2& p, std::optional<double> heading) const {
    std::optional<std::int64_t> best;
    double best_angle = kRouteHeading;
    for (std::size_t i = 0; i < lanelets_.size(); ++i) {
      if (!geom::bg::covered_by(geom::to_bpoint(p), polygons_[i])) continue;
      const double a =
          heading ? angle_between(heading_near(lanelets_[i].centre, p), *heading) : 0.0;
      if (!best || a < best_angle) best = lanelets_[i].id, best_angle = a;
    }
    return best;
  }

  const CrLanelet* find(std::int64_t id) const {
    const auto it = index_.find(id);
    return it == index_.end() ? nullptr : &lanelets_[it->second];
  }

 private:
  const std::vector<CrLanelet>& lanelets_;
  std::vector<geom::BPolygon> polygons_;
  std::map<std::int64_t, std::size_t> index_;
};

// Breadth first over successors and same-direction neighbours: the fewest lanelets from start to
// a goal lanelet.
std::vector<std::int64_t> shortest_route(const LaneletIndex& index, std::int64_t start,
                                         const std::set<std::int64_t>& goals) {
  std::map<std::int64_t, std::int64_t> came_from{{start, start}};
  std::deque<std::int64_t> open{start};
  while (!open.empty()) {
    const std::int64_t id = open.front();
    open.pop_front();
    if (goals.count(id)) {
      std::vector<std::int64_t> route{id};
      while (route.back() != start) route.push_back(came_from[route.back()]);
      std::reverse(route.begin(), route.end());
      return route;
    }
    const CrLanelet* l = index.find(id);
    if (!l) continue;
    std::vector<std::int64_t> next = l->successors;
    for (const auto& adj : {l->left_adjacent, l->right_adjacent}) {
      if (adj && adj->same_direction) next.push_back(adj->ref);
    }
    for (std::int64_t n : next) {
      if (index.find(n) && came_from.emplace(n, id).second) open.push_back(n);
    }
  }
  return {};
}

// The lanelets the logged ego passes through, in order (a step back into the lanelet before is a
// wobble at a shared bound, not a new lanelet).
std::vector<std::int64_t> logged_route(const LaneletIndex& index, const Scene& scene) {
  std::vector<Pose> path;
  for (const Frame& f : scene.frames) path.push_back(f.ego.pose);
  if (!scene.frames.empty()) {
    const auto& future = scene.frames.back().ego.future;
    path.insert(path.end(), future.begin(), future.end());
  }
  std::vector<std::int64_t> route;
  for (const Pose& p : path) {
    const auto id = index.at({p.x, p.y}, p.yaw);
    if (!id || (!route.empty() && route.back() == *id)) continue;
    if (route.size() >= 2 && route[route.size() - 2] == *id) {
      route.pop_back();
      continue;
    }
    route.push_back(*id);
  }
  return route;
}

}  // namespace

std::string add_commonroad_road(Scene& scene, const std::vector<CrLanelet>& lanelets,
                                const std::vector<std::int64_t>& intersection_lanelets,
                                const CrGoal& goal) {
  if (lanelets.empty()) return "  road: no lanelets";
  std::set<std::int64_t> map_ids;
  for (const MapElement& m : scene.map) map_ids.insert(m.id);
  // Lanes keep their lanelet ids unless one is also a map element's.
  const bool shift = std::any_of(lanelets.begin(), lanelets.end(), [&](const CrLanelet& l) {
    return map_ids.count(l.id) || map_ids.count(l.id + kLaneIdOffset);
  });
  const auto lane_id = [&](std::int64_t lanelet) {
    return shift ? lanelet + kLaneIdOffset : lanelet;
  };
  const LaneletIndex index(lanelets);
  const std::set<std::int64_t> inside(intersection_lanelets.begin(), intersection_lanelets.end());

  int limits = 0, in_intersections = 0;
  for (const CrLanelet& l : lanelets) {
    Lane lane;
    lane.id = lane_id(l.id);
    lane.centerline = l.centre;
    lane.left_boundary = l.left;
    lane.right_boundary = l.right;
    for (std::int64_t s : l.successors) {
      if (index.find(s)) lane.successors.push_back(lane_id(s));
    }
    for (std::int64_t p : l.predecessors) {
      if (index.find(p)) lane.predecessors.push_back(lane_id(p));
    }
    if (l.left_adjacent && index.find(l.left_adjacent->ref))
      lane.left = LaneNeighbour{lane_id(l.left_adjacent->ref), l.left_adjacent->same_direction};
    if (l.right_adjacent && index.find(l.right_adjacent->ref))
      lane.right = LaneNeighbour{lane_id(l.right_adjacent->ref), l.right_adjacent->same_direction};
    lane.intersection = inside.count(l.id) > 0;
    in_intersections += lane.intersection;
    lane.speed_limit = l.speed_limit;
    limits += l.speed_limit.has_value();
    std::vector<Point2> ring = l.left;
    ring.insert(ring.end(), l.right.rbegin(), l.right.rend());
    scene.drivable_area.push_back({static_cast<std::int64_t>(scene.drivable_area.size()),
                                   lane.intersection ? AreaKind::Intersection : AreaKind::Road,
                                   ring});
    scene.lanes.push_back(std::move(lane));
  }

  std::vector<std::int64_t> route;
  std::string route_from = "the logged ego";
  if (!scene.frames.empty() && (!goal.lanelets.empty() || goal.point)) {
    std::set<std::int64_t> goals(goal.lanelets.begin(), goal.lanelets.end());
    if (goal.point) {
      if (const auto g = index.at(*goal.point, std::nullopt)) goals.insert(*g);
    }
    const Pose& start = scene.frames.front().ego.pose;
    if (const auto first = index.at({start.x, start.y}, start.yaw); first && !goals.empty()) {
      route = shortest_route(index, *first, goals);
      if (!route.empty()) route_from = "the planning problem's goal";
    }
  }
  if (route.empty()) route = logged_route(index, scene);
  for (std::int64_t id : route) scene.route.push_back(lane_id(id));

  return "  road: " + std::to_string(lanelets.size()) +
         " lanes and drivable areas from the lanelets (" + std::to_string(in_intersections) +
         " in intersections, " + std::to_string(limits) + " with a speed limit" +
         (shift ? ", ids + 1000000: lanelet ids clash with map element ids" : "") + "); route of " +
         std::to_string(scene.route.size()) + " lanes from " + route_from;
}

}  // namespace gw::import
