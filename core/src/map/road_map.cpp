#include "gw/map/road_map.hpp"

#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>

#include "map/coverage_grid.hpp"
#include "map/geometry.hpp"
#include "map/tiled_polygons.hpp"

namespace gw::map {

using geom::BBox;
using geom::BPoint;
using geom::BPolygon;
namespace bg = geom::bg;

namespace {

// The ring between a lane's boundaries: the left one forward, the right one back.
std::vector<Point2> surface_of(const Lane& l) {
  if (l.polygon.size() >= 3) return l.polygon;
  if (l.left_boundary.size() < 2 || l.right_boundary.size() < 2) return {};
  std::vector<Point2> ring = l.left_boundary;
  ring.insert(ring.end(), l.right_boundary.rbegin(), l.right_boundary.rend());
  return ring;
}

double wrap(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

}  // namespace

struct RoadMap::Geometry {
  geom::TiledPolygons areas;
  std::vector<char> area_is_intersection;
  // Most point queries end here: the drivable area, the intersections, the on-route lanes.
  geom::CoverageGrid area_grid, intersection_grid, route_grid;

  std::vector<LaneShape> lanes;
  geom::TiledPolygons lane_surfaces;  // an empty polygon where the lane has no surface
  std::map<std::int64_t, int> lane_by_id;
  std::vector<int> route_rank;               // position in the route of the lane or its group
  std::vector<char> in_route_list;           // the lane itself is on Scene::route
  std::vector<std::vector<int>> successors;  // indices
  bool any_surface = false, route = false;

  const BPolygon& surface(std::size_t lane) const { return lane_surfaces.polygon(lane); }
};

RoadMap::RoadMap(const Scene& scene) : g_(std::make_unique<Geometry>()) {
  Geometry& g = *g_;
  std::vector<BPolygon> areas;
  for (const DrivableArea& a : scene.drivable_area) {
    areas.push_back(geom::polygon_of(a.polygon));
    g.area_is_intersection.push_back(a.kind == AreaKind::Intersection);
  }
  std::vector<BPolygon> intersections;
  for (std::size_t i = 0; i < areas.size(); ++i) {
    if (g.area_is_intersection[i]) intersections.push_back(areas[i]);
  }
  g.area_grid = geom::CoverageGrid(areas);
  g.intersection_grid = geom::CoverageGrid(intersections);
  g.areas = geom::TiledPolygons(std::move(areas));

  std::vector<BPolygon> surfaces;
  for (std::size_t i = 0; i < scene.lanes.size(); ++i) {
    const Lane& l = scene.lanes[i];
    LaneShape s;
    s.id = l.id;
    s.scene_index = i;
    s.surface = surface_of(l);
    s.centerline = Path::through(l.centerline);
    s.intersection = l.intersection;
    s.speed_limit = l.speed_limit;
    g.any_surface = g.any_surface || !s.surface.empty();
    surfaces.push_back(s.surface.empty() ? BPolygon{} : geom::polygon_of(s.surface));
    g.lane_by_id[l.id] = static_cast<int>(i);
    g.lanes.push_back(std::move(s));
  }
  g.lane_surfaces = geom::TiledPolygons(std::move(surfaces));

  const auto index_of_id = [&](std::int64_t id) {
    const auto it = g.lane_by_id.find(id);
    return it == g.lane_by_id.end() ? -1 : it->second;
  };
  g.successors.resize(g.lanes.size());
  for (std::size_t i = 0; i < scene.lanes.size(); ++i) {
    for (std::int64_t s : scene.lanes[i].successors) {
      if (const int j = index_of_id(s); j >= 0) g.successors[i].push_back(j);
    }
  }
  // The route's lanes and, breadth first, their same-direction neighbours: the roadblocks.
  g.route_rank.assign(g.lanes.size(), -1);
  g.in_route_list.assign(g.lanes.size(), 0);
  std::deque<int> frontier;
  for (std::size_t r = 0; r < scene.route.size(); ++r) {
    const int i = index_of_id(scene.route[r]);
    if (i < 0 || g.route_rank[static_cast<std::size_t>(i)] >= 0) continue;
    g.route_rank[static_cast<std::size_t>(i)] = static_cast<int>(r);
    g.in_route_list[static_cast<std::size_t>(i)] = 1;
    frontier.push_back(i);
  }
  g.route = !frontier.empty();
  while (!frontier.empty()) {
    const int i = frontier.front();
    frontier.pop_front();
    const Lane& l = scene.lanes[static_cast<std::size_t>(i)];
    for (const auto& n : {l.left, l.right}) {
      if (!n || !n->same_direction) continue;
      const int j = index_of_id(n->id);
      if (j < 0 || g.route_rank[static_cast<std::size_t>(j)] >= 0) continue;
      g.route_rank[static_cast<std::size_t>(j)] = g.route_rank[static_cast<std::size_t>(i)];
      frontier.push_back(j);
    }
  }
  for (std::size_t i = 0; i < g.lanes.size(); ++i) g.lanes[i].on_route = g.route_rank[i] >= 0;
  std::vector<BPolygon> route_surfaces;
  for (std::size_t i = 0; i < g.lanes.size(); ++i) {
    if (g.lanes[i].on_route && !g.lane_surfaces.empty(i))
      route_surfaces.push_back(g.lane_surfaces.polygon(i));
  }
  g.route_grid = geom::CoverageGrid(route_surfaces);
}

RoadMap::~RoadMap() = default;
RoadMap::RoadMap(RoadMap&&) noexcept = default;
RoadMap& RoadMap::operator=(RoadMap&&) noexcept = default;

bool RoadMap::has_drivable_area() const {
  return g_->areas.size() > 0;
}
bool RoadMap::has_lane_surfaces() const {
  return g_->any_surface;
}
bool RoadMap::has_route() const {
  return g_->route;
}

bool RoadMap::in_drivable_area(const Point2& p) const {
  if (const auto known = g_->area_grid.inside(p.x, p.y)) return *known;
  return g_->areas.any_within(geom::to_bpoint(p), [](std::size_t) { return true; });
}

double RoadMap::distance_to_drivable_area(const Point2& p) const {
  if (in_drivable_area(p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < g_->areas.size(); ++i)
    best = std::min(best, bg::distance(geom::to_bpoint(p), g_->areas.polygon(i)));
  return best;
}

bool RoadMap::in_intersection(const Point2& p) const {
  if (const auto known = g_->intersection_grid.inside(p.x, p.y)) return *known;
  const auto& is = g_->area_is_intersection;
  return g_->areas.any_within(geom::to_bpoint(p), [&](std::size_t i) { return is[i] != 0; });
}

void RoadMap::lanes_containing(const Point2& p, std::vector<int>& out) const {
  g_->lane_surfaces.within(geom::to_bpoint(p), out);
}

bool RoadMap::in_route_lane(const Point2& p) const {
  if (const auto known = g_->route_grid.inside(p.x, p.y)) return *known;
  const auto& lanes = g_->lanes;
  return g_->lane_surfaces.any_within(geom::to_bpoint(p),
                                      [&](std::size_t i) { return lanes[i].on_route; });
}

bool RoadMap::quad_intersects_lane(const Quad& quad, int lane) const {
  return g_->lane_surfaces.intersects(geom::ring_of(quad), static_cast<std::size_t>(lane));
}

bool RoadMap::quad_within_lane(const Quad& quad, int lane) const {
  const BPolygon& surface = g_->surface(static_cast<std::size_t>(lane));
  if (surface.outer().empty()) return false;
  return bg::within(geom::ring_of(quad), surface);
}

const std::vector<LaneShape>& RoadMap::lanes() const {
  return g_->lanes;
}

int RoadMap::lane_index(std::int64_t id) const {
  const auto it = g_->lane_by_id.find(id);
  return it == g_->lane_by_id.end() ? -1 : it->second;
}

int RoadMap::starting_lane(const Pose& rear_axle, const Point2& centre,
                           const Quad& footprint) const {
  const Geometry& g = *g_;
  const BPoint axle{rear_axle.x, rear_axle.y};
  int best = -1;
  double best_error = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < g.lanes.size(); ++i) {
    if (!g.lanes[i].on_route || g.lane_surfaces.empty(i) || !bg::intersects(axle, g.surface(i)))
      continue;
    const auto& vertices = g.lanes[i].centerline.vertices();
    if (vertices.empty()) continue;
    std::size_t nearest = 0;
    double nearest_d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const double d = std::hypot(vertices[k].x - rear_axle.x, vertices[k].y - rear_axle.y);
      if (d < nearest_d) nearest_d = d, nearest = k;
    }
    // np.argmin keeps the first of equal errors.
    const double error = std::abs(wrap(vertices[nearest].yaw - rear_axle.yaw));
    if (error < best_error) {
      best_error = error;
      best = static_cast<int>(i);
    }
  }
  if (best >= 0) return best;

  const BPoint c = geom::to_bpoint(centre);
  const geom::QuadRing box = geom::ring_of(footprint);
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < g.lanes.size(); ++i) {
    if (!g.lanes[i].on_route || g.lane_surfaces.empty(i)) continue;
    if (bg::within(c, g.surface(i))) return static_cast<int>(i);
    const double d = bg::distance(box, g.surface(i));
    if (d < closest) closest = d, best = static_cast<int>(i);
  }
  if (best >= 0) return best;
  // On-route lanes without surfaces: the one whose centerline passes nearest.
  for (std::size_t i = 0; i < g.lanes.size(); ++i) {
    if (!g.lanes[i].on_route) continue;
    const double d = g.lanes[i].centerline.distance(centre);
    if (d < closest) closest = d, best = static_cast<int>(i);
  }
  return best;
}

Path RoadMap::route_centerline(int start) const {
  const Geometry& g = *g_;
  if (start < 0 || static_cast<std::size_t>(start) >= g.lanes.size()) return {};
  std::vector<Pose> vertices;
  std::set<int> visited;
  int lane = start;
  for (int depth = 0; depth < 30 && lane >= 0 && visited.insert(lane).second; ++depth) {
    const auto& v = g.lanes[static_cast<std::size_t>(lane)].centerline.vertices();
    vertices.insert(vertices.end(), v.begin(), v.end());
    int next = -1;
    for (int s : g.successors[static_cast<std::size_t>(lane)]) {
      const auto si = static_cast<std::size_t>(s);
      if (g.route_rank[si] < 0) continue;
      if (next < 0) {
        next = s;
        continue;
      }
      const auto ni = static_cast<std::size_t>(next);
      if (g.route_rank[si] > g.route_rank[ni] ||
          (g.route_rank[si] == g.route_rank[ni] && g.in_route_list[si] && !g.in_route_list[ni]))
        next = s;
    }
    lane = next;
  }
  return Path(std::move(vertices));
}

}  // namespace gw::map
