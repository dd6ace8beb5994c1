#include "gw/score/pdm_closed.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "gw/score/ego_box.hpp"
#include "gw/score/observation.hpp"
#include "gw/score/pdm_scorer.hpp"
#include "gw/sim/idm_policy.hpp"
#include "gw/sim/tracked_simulation.hpp"
#include "map/geometry.hpp"

namespace gw::score {

namespace {

namespace bg = geom::bg;
using Multi = bg::model::multi_polygon<geom::BPolygon>;

// pdm_closed_planner.yaml
constexpr std::array<double, 5> kSpeedLimitFractions = {0.2, 0.4, 0.6, 0.8, 1.0};
constexpr double kFallbackTargetSpeed = 15.0;
constexpr double kMinGap = 1.0, kHeadway = 1.5, kAccelMax = 1.5, kDecelMax = 3.0;
constexpr double kAccelExponent = 10;  // BatchIDMPolicy.propagate
constexpr std::array<double, 2> kLateralOffsets = {-1.0, 1.0};
constexpr int kTrajectoryPoses = 80;        // the planner's trajectory_sampling (8 s)
constexpr int kLeadingAgentUpdateRate = 2;  // PDMGenerator
// PDMScorerConfig's defaults, which PDM-Closed's own scorer keeps: v1.1's dataclass says 0.1 m,
// v2's 5 m.
constexpr double kOwnProgressThresholdV1 = 0.1, kOwnProgressThresholdV2 = 5.0;

// The path ahead buffered by half the ego's width with square ends (shapely's CAP_STYLE.square
// is a flat end one buffer distance beyond the line; joins round, 16 segments a quarter), and
// its axis: nothing farther than half the width from the axis can touch it.
struct Corridor {
  Multi area;
  bg::model::linestring<geom::BPoint> axis;  // the path extended at both ends
  double half_width = 0;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // the area's bounding box
  mutable std::map<int, bool> lanes_crossing;         // red lanes asked about so far

  bool touches(const TrackBox& b) const {
    if (axis.size() < 2) return false;
    const Point2& c = b.centre;
    if (c.x + b.radius < min_x || c.x - b.radius > max_x || c.y + b.radius < min_y ||
        c.y - b.radius > max_y)
      return false;
    if (bg::distance(geom::to_bpoint(b.centre), axis) > half_width + b.radius) return false;
    return bg::intersects(geom::ring_of(b.corners), area);
  }
};

Corridor driving_corridor(const std::vector<Point2>& ahead, double half_width) {
  Corridor c;
  c.half_width = half_width;
  for (const Point2& p : ahead) c.axis.push_back(geom::to_bpoint(p));
  if (c.axis.size() < 2) return c;
  const auto extend = [half_width](geom::BPoint& end, const geom::BPoint& inner) {
    const double dx = end.x() - inner.x(), dy = end.y() - inner.y();
    const double len = std::hypot(dx, dy);
    if (len <= 0) return;
    end = {end.x() + dx / len * half_width, end.y() + dy / len * half_width};
  };
  extend(c.axis.front(), c.axis[1]);
  extend(c.axis.back(), c.axis[c.axis.size() - 2]);
  namespace bs = bg::strategy::buffer;
  bg::buffer(c.axis, c.area, bs::distance_symmetric<double>(half_width), bs::side_straight(),
             bs::join_round(64), bs::end_flat(), bs::point_circle(64));
  bg::model::box<geom::BPoint> bounds;
  bg::envelope(c.area, bounds);
  c.min_x = bounds.min_corner().x();
  c.min_y = bounds.min_corner().y();
  c.max_x = bounds.max_corner().x();
  c.max_y = bounds.max_corner().y();
  return c;
}

// Shapely's distance from a box to a polygon (a red lane): 0 when they share a point, else the
// nearest pair of edges. Boost's own builds an R-tree of the polygon's segments on every call.
double box_polygon_distance(const map::Quad& box, const geom::BPolygon& polygon) {
  const auto& ring = polygon.outer();
  if (ring.size() < 2) return std::numeric_limits<double>::infinity();
  for (const Point2& c : box) {
    if (bg::covered_by(geom::to_bpoint(c), polygon)) return 0.0;
  }
  // A polygon wholly inside the box has its first vertex there (a degenerate quad is a point).
  const Point2 first{ring[0].x(), ring[0].y()};
  if (geom::quads_intersect(box, {first, first, first, first})) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j + 1 < ring.size(); ++j) {
    const Point2 p{ring[j].x(), ring[j].y()}, q{ring[j + 1].x(), ring[j + 1].y()};
    for (std::size_t i = 0; i < 4; ++i) {
      const Point2 &a = box[i], &b = box[(i + 1) % 4];
      if (geom::segments_cross(a, b, p, q)) return 0.0;
      best = std::min(best, geom::segment_distance2(a, b, p, q));
    }
  }
  return std::sqrt(best);
}

struct IdmState {
  double progress = 0, velocity = 0;
};
struct LeadingAgent {
  double progress = 0, velocity = 0, length_rear = 0;
};

// BatchIDMPolicy.propagate for one proposal.
IdmState propagate(const IdmState& s, const LeadingAgent& lead, double target_velocity, double dt) {
  sim::IdmParameters p{target_velocity, kMinGap, kHeadway, kAccelMax, kDecelMax, kAccelExponent};
  const double accel = sim::idm_acceleration(
      p, s.velocity, lead.progress - s.progress - lead.length_rear, lead.velocity);
  return {s.progress + dt * s.velocity, s.velocity + dt * accel};
}

struct Obstacle {
  bool red_light = false;
  const TrackBox* box = nullptr;  // an object
  int lane = -1;                  // a red lane
  double progress = 0;
};

class Generator {
 public:
  Generator(const map::RoadMap& map, const Observation& obs, const sim::VehicleParameters& vehicle,
            const std::vector<double>& targets)
      : obs_(obs), vehicle_(vehicle), targets_(targets) {
    // Only red lanes are obstacles.
    for (const auto& red : obs.red_lanes) {
      for (int lane : red) {
        const auto& surface = map.lanes()[static_cast<std::size_t>(lane)].surface;
        if (!surface.empty() && !lane_polygons_.count(lane))
          lane_polygons_[lane] = geom::polygon_of(surface);
      }
    }
  }

  // The proposals of one path, one per IDM policy, from the logged ego.
  std::vector<sim::EgoTrajectory> unroll(const map::Path& path, const sim::EgoSimState& ego) {
    const std::size_t n = targets_.size();
    std::vector<std::vector<IdmState>> idm(n, std::vector<IdmState>(kScorePoses + 1));
    std::vector<std::vector<LeadingAgent>> lead(n, std::vector<LeadingAgent>(kScorePoses + 1));
    std::vector<sim::EgoTrajectory> states(n, sim::EgoTrajectory(kScorePoses + 1));
    const double start = path.project({ego.x, ego.y});
    const Pose start_pose = path.at(start);
    for (std::size_t p = 0; p < n; ++p) {
      idm[p][0] = {start, ego.vx};
      states[p][0] = pose_state(start_pose);
    }
    const double max_target = *std::max_element(targets_.begin(), targets_.end());
    const Corridor corridor = driving_corridor(
        path.between(start, start + std::abs(max_target) * kTrajectoryPoses * kScoreDt),
        vehicle_.width / 2);

    for (int t = 1; t <= kScorePoses; ++t) {
      const auto ti = static_cast<std::size_t>(t);
      if (t % kLeadingAgentUpdateRate != 0) {
        for (std::size_t p = 0; p < n; ++p) lead[p][ti] = lead[p][ti - 1];
      } else {
        update_leading_agents(path, corridor, t, idm, states, lead);
      }
      for (std::size_t p = 0; p < n; ++p) {
        idm[p][ti] = propagate(idm[p][ti - 1], lead[p][ti], targets_[p], kScoreDt);
        states[p][ti] = pose_state(path.at(idm[p][ti].progress));
      }
    }
    return states;
  }

 private:
  static sim::EgoSimState pose_state(const Pose& p) {
    sim::EgoSimState s;
    s.x = p.x;
    s.y = p.y;
    s.heading = p.yaw;
    return s;
  }

  // PDMGenerator._update_leading_agents, with its one array reused across the path's proposals
  // (a value one proposal does not set is the previous proposal's).
  void update_leading_agents(const map::Path& path, const Corridor& corridor, int t,
                             const std::vector<std::vector<IdmState>>& idm,
                             const std::vector<sim::EgoTrajectory>& states,
                             std::vector<std::vector<LeadingAgent>>& lead) {
    const auto ti = static_cast<std::size_t>(t);
    std::vector<Obstacle> obstacles;
    for (const TrackBox& b : obs_.at(t)) {
      if (obs_.collided.count(b.track)) continue;
      if (!corridor.touches(b)) continue;
      obstacles.push_back({false, &b, -1, path.project(b.centre)});
    }
    for (int lane : obs_.red_lanes[ti]) {
      if (obs_.ignored_red_lanes.count(lane)) continue;
      const auto it = lane_polygons_.find(lane);
      if (it == lane_polygons_.end()) continue;
      // The corridor is the path's: whether a lane crosses it is asked once per path.
      auto [known, inserted] = corridor.lanes_crossing.try_emplace(lane, false);
      if (inserted) known->second = bg::intersects(it->second, corridor.area);
      if (!known->second) continue;
      geom::BPoint c;
      bg::centroid(it->second, c);
      obstacles.push_back({true, nullptr, lane, path.project({c.x(), c.y()})});
    }

    LeadingAgent reused;  // zeros at each update
    for (std::size_t p = 0; p < targets_.size(); ++p) {
      const double ego_progress = idm[p][ti - 1].progress;
      const Obstacle* nearest = nullptr;
      double nearest_distance = std::numeric_limits<double>::infinity();
      const sim::EgoSimState& prev = states[p][ti - 1];
      const map::Quad ego = ego_box(prev, vehicle_).corners;
      for (const Obstacle& o : obstacles) {
        if (!(o.progress > ego_progress)) continue;
        const double d = o.red_light ? box_polygon_distance(ego, lane_polygons_.at(o.lane))
                                     : geom::box_distance(ego, o.box->corners);
        if (d < nearest_distance) nearest_distance = d, nearest = &o;
      }
      if (nearest) {
        reused.progress = ego_progress + nearest_distance;
        if (!nearest->red_light)
          reused.velocity = leading_velocity(prev.heading, nearest->box->track);
      } else {
        reused.progress = path.length();
        reused.length_rear = vehicle_.length() / 2;
      }
      lead[p][ti] = reused;
    }
  }

  // The leading agent's speed along the ego's heading (0 for a static object).
  double leading_velocity(double ego_heading, int track) const {
    const TrackInfo& info = obs_.tracks[static_cast<std::size_t>(track)];
    if (!info.is_agent) return 0.0;
    const double relative = std::atan2(std::sin(info.first_heading - ego_heading),
                                       std::cos(info.first_heading - ego_heading));
    return info.first_speed * std::cos(relative);
  }

  const Observation& obs_;
  const sim::VehicleParameters& vehicle_;
  const std::vector<double>& targets_;
  std::map<int, geom::BPolygon> lane_polygons_;
};

// PDM-Closed's own score of each proposal: NAVSIM's aggregation with its own progress threshold;
// what the scene cannot say counts as passed.
std::vector<double> own_scores(const std::vector<ProposalMetrics>& m, bool v2) {
  const auto ep =
      normalised_progress(m, v2, v2 ? kOwnProgressThresholdV2 : kOwnProgressThresholdV1);
  std::vector<double> out(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double progress = ep[i].value_or(1.0);
    if (v2) {
      const double weighted =
          (5 * progress + 5 * m[i].ttc + 2 * m[i].lk.value_or(1.0) + 2 * m[i].history_comfort) / 14;
      out[i] = m[i].multiplicative_v2() * weighted;
    } else {
      out[i] = m[i].multiplicative_v1() * (5 * progress + 5 * m[i].ttc_v1 + 2 * m[i].comfort) / 12;
    }
  }
  return out;
}

int argmax(const std::vector<double>& v) {
  return static_cast<int>(std::max_element(v.begin(), v.end()) - v.begin());
}

}  // namespace

PdmClosed run_pdm_closed(const Scene& scene, std::size_t frame, const map::RoadMap& map,
                         const sim::EgoSimState& ego, const sim::VehicleParameters& vehicle) {
  PdmClosed out;
  const EgoBox box = ego_box(ego, vehicle);
  out.starting_lane = map.starting_lane({ego.x, ego.y, ego.heading}, box.centre, box.corners);
  if (out.starting_lane < 0) return out;
  out.centerline = map.route_centerline(out.starting_lane);
  if (out.centerline.empty()) return out;
  out.available = true;

  const auto& lane = map.lanes()[static_cast<std::size_t>(out.starting_lane)];
  out.target_speed_limit = lane.speed_limit.value_or(kFallbackTargetSpeed);
  std::vector<double> targets;
  for (double f : kSpeedLimitFractions) targets.push_back(f * out.target_speed_limit);

  const Observation obs = constant_velocity_observation(scene, frame, map, box.corners, box.centre);
  Generator generator(map, obs, vehicle, targets);
  std::vector<map::Path> paths{out.centerline};
  for (double offset : kLateralOffsets) paths.push_back(out.centerline.offset(offset));
  for (const map::Path& path : paths) {
    for (sim::EgoTrajectory& p : generator.unroll(path, ego)) out.proposals.push_back(std::move(p));
  }
  for (const sim::EgoTrajectory& p : out.proposals)
    out.simulated.push_back(sim::simulate_tracked(p, ego, vehicle, kScoreDt));

  ScoreContext ctx;
  ctx.map = &map;
  ctx.observation = &obs;
  ctx.centerline = out.centerline;
  ctx.vehicle = vehicle;
  ctx.check_history_comfort = false;
  const std::vector<ProposalMetrics> metrics = measure_proposals(out.simulated, ctx);
  out.scores_v1 = own_scores(metrics, false);
  out.scores_v2 = own_scores(metrics, true);
  out.chosen_v1 = argmax(out.scores_v1);
  out.chosen_v2 = argmax(out.scores_v2);
  return out;
}

}  // namespace gw::score
