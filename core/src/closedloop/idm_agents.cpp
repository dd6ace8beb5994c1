#include "gw/closedloop/idm_agents.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gw/map/path.hpp"
#include "gw/score/observation.hpp"
#include "gw/sim/ego_state.hpp"
#include "map/box_geometry.hpp"

namespace gw::closedloop {

namespace {

constexpr double kMinimumPathLength = 20.0;  // idm_agents_observation.yaml minimum_path_length
constexpr double kRadius = 100.0;            // idm_agents_observation.yaml radius
constexpr std::size_t kMaxLanes = 64;        // a path never grows past this many lanes

// Something an agent's path may run into.
struct Obstacle {
  map::Quad box;
  Point2 centre;
  double radius = 0;
  double speed = 0, heading = 0;  // speed along `heading`
  std::int64_t id = 0;            // the IDM agent's own id (to skip itself); 0 otherwise
  bool idm = false;
};

double half_diagonal(const BoxSize& s) {
  return 0.5 * std::hypot(s.length, s.width);
}

}  // namespace

bool is_idm_class(AgentClass c) {
  return c == AgentClass::Car || c == AgentClass::Truck || c == AgentClass::Bus ||
         c == AgentClass::Trailer || c == AgentClass::ConstructionVehicle;
}

struct IdmAgents::Agent {
  std::int64_t id = 0;
  AgentClass cls = AgentClass::Car;
  BoxSize size;
  std::vector<int> lanes;           // RoadMap lane indices, in driving order
  std::vector<double> lane_starts;  // arc length where each lane begins on `path`
  map::Path path;
  double progress = 0, velocity = 0, target = 10.0;

  Pose pose() const { return path.at(progress); }
  map::Quad box() const { return score::box_corners(pose(), size.length, size.width); }

  void rebuild(const map::RoadMap& map) {
    std::vector<Pose> vertices;
    lane_starts.clear();
    double length = 0;
    for (int l : lanes) {
      const map::Path& c = map.lanes()[static_cast<std::size_t>(l)].centerline;
      lane_starts.push_back(length);
      length += c.length();
      for (const Pose& v : c.vertices()) vertices.push_back(v);
    }
    path = map::Path(std::move(vertices));
  }

  // Adds successors while less than the minimum path length is left (IDMAgent.plan_route).
  void extend(const Scene& scene, const map::RoadMap& map) {
    bool grown = false;
    while (path.length() - progress < kMinimumPathLength && lanes.size() < kMaxLanes) {
      const Lane& last =
          scene.lanes[map.lanes()[static_cast<std::size_t>(lanes.back())].scene_index];
      int next = -1;
      for (std::int64_t s : last.successors) {
        next = map.lane_index(s);
        if (next >= 0) break;
      }
      if (next < 0) break;
      lanes.push_back(next);
      rebuild(map);
      grown = true;
    }
    (void)grown;
  }
};

IdmAgents::~IdmAgents() = default;
std::size_t IdmAgents::size() const {
  return agents_.size();
}
IdmAgents::IdmAgents(IdmAgents&&) noexcept = default;
IdmAgents& IdmAgents::operator=(IdmAgents&&) noexcept = default;

IdmAgents::IdmAgents(const Scene& scene, const map::RoadMap& map,
                     const std::vector<SimAgent>& vehicles, const map::Quad& ego_box,
                     sim::IdmParameters params)
    : scene_(&scene), map_(&map), params_(params) {
  std::vector<SimAgent> sorted = vehicles;
  std::sort(sorted.begin(), sorted.end(),
            [](const SimAgent& a, const SimAgent& b) { return a.id < b.id; });
  std::vector<map::Quad> placed = {ego_box};
  std::vector<int> containing;
  for (const SimAgent& v : sorted) {
    if (!is_idm_class(v.cls)) continue;
    const Point2 centre{v.pose.x, v.pose.y};
    map.lanes_containing(centre, containing);
    int best = -1;
    double best_diff = std::numeric_limits<double>::infinity(), best_progress = 0;
    for (int l : containing) {
      const map::Path& c = map.lanes()[static_cast<std::size_t>(l)].centerline;
      if (c.empty()) continue;
      const double s = c.project(centre);
      const double diff = std::abs(sim::normalize_angle(c.at(s).yaw - v.pose.yaw));
      if (diff < best_diff) {
        best = l;
        best_diff = diff;
        best_progress = s;
      }
    }
    if (best < 0) {
      left_out_.push_back(v.id);
      continue;
    }
    Agent a;
    a.id = v.id;
    a.cls = v.cls;
    a.size = v.size;
    a.lanes = {best};
    a.rebuild(map);
    a.progress = best_progress;
    a.velocity = std::isfinite(v.speed()) ? v.speed() : 0.0;
    const auto& limit = map.lanes()[static_cast<std::size_t>(best)].speed_limit;
    a.target = limit && *limit > 0 ? *limit : params_.target_velocity;
    const map::Quad box = a.box();
    const bool overlaps = std::any_of(placed.begin(), placed.end(), [&](const map::Quad& q) {
      return geom::quads_intersect(q, box);
    });
    if (overlaps) {
      left_out_.push_back(v.id);
      continue;
    }
    placed.push_back(box);
    a.extend(scene, map);
    agents_.push_back(std::move(a));
  }
}

void IdmAgents::step(const sim::EgoSimState& ego, const map::Quad& ego_box,
                     const std::vector<SimAgent>& open_loop,
                     const std::vector<std::int64_t>& red_lanes, double dt) {
  // Leave the run beyond the radius (IDMAgentManager._filter_agents_out_of_range).
  const Point2 ego_centre{(ego_box[0].x + ego_box[2].x) / 2, (ego_box[0].y + ego_box[2].y) / 2};
  agents_.erase(std::remove_if(agents_.begin(), agents_.end(),
                               [&](const Agent& a) {
                                 const Pose p = a.pose();
                                 return std::hypot(p.x - ego_centre.x, p.y - ego_centre.y) >
                                        kRadius;
                               }),
                agents_.end());

  std::vector<Obstacle> obstacles;
  obstacles.reserve(agents_.size() + open_loop.size() + 1);
  obstacles.push_back({ego_box, ego_centre,
                       0.5 * std::hypot(ego_box[0].x - ego_box[2].x, ego_box[0].y - ego_box[2].y),
                       std::hypot(ego.vx, ego.vy), ego.heading, 0, false});
  for (const SimAgent& o : open_loop) {
    obstacles.push_back({score::box_corners(o.pose, o.size.length, o.size.width),
                         {o.pose.x, o.pose.y},
                         half_diagonal(o.size),
                         0.0,
                         o.pose.yaw,
                         0,
                         false});
  }
  const std::size_t first_idm = obstacles.size();
  for (const Agent& a : agents_) {
    const Pose p = a.pose();
    obstacles.push_back(
        {a.box(), {p.x, p.y}, half_diagonal(a.size), a.velocity, p.yaw, a.id, true});
  }

  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = agents_[i];
    a.extend(*scene_, *map_);
    const Pose pose = a.pose();
    const map::Quad box = a.box();
    const double to_go = a.path.length() - a.progress;
    const std::vector<Point2> ahead = a.path.between(a.progress, a.path.length());
    const double half_width = a.size.width / 2;

    double gap = std::numeric_limits<double>::infinity(), lead_speed = 0;
    bool found = false;
    const double own_radius = half_diagonal(a.size);
    for (const Obstacle& o : obstacles) {
      if (o.idm && o.id == a.id) continue;
      const double dx = o.centre.x - pose.x, dy = o.centre.y - pose.y, d2 = dx * dx + dy * dy;
      // Farther than the path reaches, or than the nearest leader found so far can be.
      const double reach = to_go + o.radius + half_width;
      if (d2 > reach * reach) continue;
      const double nearest = gap + o.radius + own_radius;
      if (found && d2 > nearest * nearest) continue;
      bool on_path = false;
      const double near = (half_width + o.radius) * (half_width + o.radius);
      for (std::size_t j = 0; j + 1 < ahead.size() && !on_path; ++j) {
        // The box's circle must reach the segment's buffer before the exact test.
        if (geom::point_segment_distance2(o.centre, ahead[j], ahead[j + 1]) > near) continue;
        on_path = geom::box_segment_distance(o.box, ahead[j], ahead[j + 1]) <= half_width;
      }
      if (!on_path) continue;
      const double d = geom::box_distance(box, o.box);
      if (d < gap) {
        gap = d;
        // The longitudinal part of its velocity along this agent's heading.
        lead_speed = o.speed * std::cos(sim::normalize_angle(o.heading - pose.yaw));
        found = true;
      }
    }
    // A red light at the start of a lane ahead stands like a stopped car at the line.
    for (std::size_t j = 1; j < a.lanes.size(); ++j) {
      const std::int64_t lane_id = map_->lanes()[static_cast<std::size_t>(a.lanes[j])].id;
      if (std::find(red_lanes.begin(), red_lanes.end(), lane_id) == red_lanes.end()) continue;
      const double d = a.lane_starts[j] - a.progress - a.size.length / 2;
      if (d >= 0 && d < gap) {
        gap = d;
        lead_speed = 0;
        found = true;
      }
      break;
    }
    if (!found) {
      gap = to_go - a.size.length / 2;  // the path's end, as a standing leader
      lead_speed = 0;
    }
    sim::IdmParameters p = params_;
    p.target_velocity = a.target;
    const double accel = sim::idm_acceleration(p, a.velocity, gap, lead_speed);
    a.progress += dt * a.velocity;
    a.velocity = std::max(0.0, a.velocity + dt * accel);
    a.progress = std::min(a.progress, a.path.length());
    // The others see this agent where it is now.
    Obstacle& mine = obstacles[first_idm + i];
    const Pose np = a.pose();
    mine.box = a.box();
    mine.centre = {np.x, np.y};
    mine.speed = a.velocity;
    mine.heading = np.yaw;
  }
}

std::vector<SimAgent> IdmAgents::agents() const {
  std::vector<SimAgent> out;
  out.reserve(agents_.size());
  for (const Agent& a : agents_) {
    const Pose p = a.pose();
    out.push_back({a.id, a.cls, a.size, p, a.velocity * std::cos(p.yaw),
                   a.velocity * std::sin(p.yaw), AgentMotion::Idm});
  }
  return out;
}

}  // namespace gw::closedloop
