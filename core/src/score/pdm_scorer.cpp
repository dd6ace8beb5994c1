#include "gw/score/pdm_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "gw/score/ego_box.hpp"
#include "gw/sim/relative_angle.hpp"
#include "map/geometry.hpp"

namespace gw::score {

namespace {

namespace bg = geom::bg;

constexpr double kStoppedEgoCollision = 5e-2;  // get_collision_type's stopped_speed_threshold
constexpr double kStoppedTrack = 5e-3;         // nuPlan's is_track_stopped
constexpr double kStoppedEgoTtc = 5e-3;        // PDMScorerConfig.stopped_speed_threshold
constexpr double kDirectionHorizon = 1.0, kDirectionCompliance = 2.0, kDirectionViolation = 6.0;
constexpr double kLaneDeviation = 0.5, kLaneWindow = 2.0;
constexpr int kTtcLookAhead[] = {0, 3, 6, 9};  // np.arange(0, 10, 3): 1 s at 0.3 s
constexpr int kTtcV2LastStep = kScorePoses - 9;

// The ego's boxes along one proposal.
struct EgoSteps {
  std::vector<EgoBox> boxes;
  std::vector<geom::QuadRing> rings;
};

EgoSteps ego_steps(const sim::EgoTrajectory& states, const sim::VehicleParameters& v) {
  EgoSteps e;
  for (const sim::EgoSimState& s : states) {
    e.boxes.push_back(ego_box(s, v));
    e.rings.push_back(geom::ring_of(e.boxes.back().corners));
  }
  return e;
}

bool agent_ahead(const sim::EgoSimState& ego, const Point2& agent) {
  return sim::agent_ahead(ego.x, ego.y, ego.heading, agent);
}
bool agent_behind(const sim::EgoSimState& ego, const Point2& agent) {
  return sim::agent_behind(ego.x, ego.y, ego.heading, agent);
}

bool near(const EgoBox& ego, const TrackBox& track) {
  const double reach = ego.radius + track.radius;
  const double dx = ego.centre.x - track.centre.x, dy = ego.centre.y - track.centre.y;
  return dx * dx + dy * dy <= reach * reach;
}

// The box's centroid: the mean of its corners (a rectangle's centroid).
Point2 centroid(const map::Quad& q) {
  return {(q[0].x + q[1].x + q[2].x + q[3].x) / 4, (q[0].y + q[1].y + q[2].y + q[3].y) / 4};
}

CollisionType collision_type(const sim::EgoSimState& ego, const EgoBox& box, const TrackInfo& info,
                             const TrackBox& track) {
  if (std::hypot(ego.vx, ego.vy) <= kStoppedEgoCollision) return CollisionType::StoppedEgo;
  if (!info.is_agent || info.first_speed <= kStoppedTrack) return CollisionType::StoppedTrack;
  if (agent_behind(ego, centroid(track.corners))) return CollisionType::ActiveRear;
  const geom::BSegment bumper{geom::to_bpoint(box.corners[0]), geom::to_bpoint(box.corners[3])};
  if (bg::intersects(bumper, geom::ring_of(track.corners))) return CollisionType::ActiveFront;
  return CollisionType::ActiveLateral;
}

void ego_areas(const map::RoadMap& map, const EgoSteps& steps, bool area, bool lanes, bool route,
               ProposalMetrics& m) {
  const std::size_t n = steps.boxes.size();
  m.off_road_steps.assign(n, 0);
  m.oncoming_steps.assign(n, 0);
  m.multiple_lanes_steps.assign(n, 0);
  std::vector<int> containing;
  std::vector<std::pair<int, int>> count;  // (lane, corners inside it), reused
  for (std::size_t t = 0; t < n; ++t) {
    const EgoBox& b = steps.boxes[t];
    if (area) {
      for (const Point2& c : b.corners) {
        if (!map.in_drivable_area(c)) {
          m.off_road_steps[t] = 1;
          break;
        }
      }
    }
    if (!lanes) continue;
    // in_multiple_lanes: corners in more than one lane, and no lane holds all four.
    count.clear();
    for (const Point2& c : b.corners) {
      map.lanes_containing(c, containing);
      for (int l : containing) {
        auto it =
            std::find_if(count.begin(), count.end(), [l](const auto& e) { return e.first == l; });
        if (it == count.end())
          count.emplace_back(l, 1);
        else
          ++it->second;
      }
    }
    const bool one_holds_all =
        std::any_of(count.begin(), count.end(), [](const auto& e) { return e.second == 4; });
    m.multiple_lanes_steps[t] = count.size() > 1 && !one_holds_all;
    if (route) m.oncoming_steps[t] = !map.in_route_lane(b.centre);
  }
}

void no_at_fault_collisions(const sim::EgoTrajectory& states, const EgoSteps& steps,
                            const ScoreContext& ctx, ProposalMetrics& m) {
  const Observation& obs = *ctx.observation;
  std::set<int> collided = obs.collided;
  for (int t = 0; t <= kScorePoses; ++t) {
    const auto ti = static_cast<std::size_t>(t);
    const bool off_lane = m.multiple_lanes_steps[ti] || m.off_road_steps[ti];
    for (const TrackBox& track : obs.at(t)) {
      if (collided.count(track.track) || !near(steps.boxes[ti], track)) continue;
      if (!geom::quads_intersect(steps.boxes[ti].corners, track.corners)) continue;
      const TrackInfo& info = obs.tracks[static_cast<std::size_t>(track.track)];
      const CollisionType type = collision_type(states[ti], steps.boxes[ti], info, track);
      const bool at_fault = type == CollisionType::ActiveFront ||
                            type == CollisionType::StoppedTrack ||
                            (off_lane && type == CollisionType::ActiveLateral);
      if (!at_fault) {
        collided.insert(track.track);
        continue;
      }
      // The first collision at the worst score explains it.
      const double score = info.is_agent ? 0.0 : 0.5;
      if (score < m.nc) {
        m.nc = score;
        m.collision = CollisionEvent{t, track.track, type};
      }
    }
  }
}

void drivable_area(const EgoSteps& steps, const map::RoadMap& map, ProposalMetrics& m) {
  m.dac = 1.0;
  for (std::size_t t = 0; t < m.off_road_steps.size(); ++t) {
    if (!m.off_road_steps[t]) continue;
    m.dac = 0.0;
    // The corner furthest outside at the first step off the area.
    OffRoadEvent e{static_cast<int>(t), 0, -1};
    for (int c = 0; c < 4; ++c) {
      const double d =
          map.distance_to_drivable_area(steps.boxes[t].corners[static_cast<std::size_t>(c)]);
      if (d > e.outside_m) e.corner = c, e.outside_m = d;
    }
    m.off_road = e;
    return;
  }
}

void driving_direction(const EgoSteps& steps, ProposalMetrics& m) {
  const std::size_t n = steps.boxes.size();
  std::vector<double> progress(n, 0.0);
  for (std::size_t t = 1; t < n; ++t) {
    if (!m.oncoming_steps[t]) continue;
    progress[t] = std::hypot(steps.boxes[t].centre.x - steps.boxes[t - 1].centre.x,
                             steps.boxes[t].centre.y - steps.boxes[t - 1].centre.y);
  }
  const int horizon = static_cast<int>(kDirectionHorizon / kScoreDt);
  OncomingEvent worst;
  for (std::size_t t = 0; t < n; ++t) {
    double sum = 0;
    for (std::size_t k = t >= static_cast<std::size_t>(horizon) ? t - horizon : 0; k <= t; ++k)
      sum += progress[k];
    if (sum > worst.metres) worst = {static_cast<int>(t), sum};
  }
  m.ddc = worst.metres < kDirectionCompliance  ? 1.0
          : worst.metres < kDirectionViolation ? 0.5
                                               : 0.0;
  if (worst.metres > 0) m.oncoming = worst;
}

void traffic_lights(const EgoSteps& steps, const ScoreContext& ctx, ProposalMetrics& m) {
  m.tlc = 1.0;
  const Observation& obs = *ctx.observation;
  for (int t = 0; t <= kScorePoses; ++t) {
    for (int lane : obs.red_lanes[static_cast<std::size_t>(t)]) {
      if (!ctx.map->quad_intersects_lane(steps.boxes[static_cast<std::size_t>(t)].corners, lane))
        continue;
      m.tlc = 0.0;
      m.red_light = RedLightEvent{t, ctx.map->lanes()[static_cast<std::size_t>(lane)].id};
      return;
    }
  }
}

void time_to_collision(const sim::EgoTrajectory& states, const EgoSteps& steps,
                       const ScoreContext& ctx, ProposalMetrics& m) {
  const Observation& obs = *ctx.observation;
  std::set<int> collided = obs.collided;
  for (int t = 0; t <= kScorePoses && !m.ttc_event; ++t) {
    const auto ti = static_cast<std::size_t>(t);
    const sim::EgoSimState& s = states[ti];
    const double speed = std::hypot(s.vx, s.vy);
    const double dx = std::cos(s.heading) * speed, dy = std::sin(s.heading) * speed;
    // A slow ego has no time to collision (and marks no agent as passed).
    if (speed < kStoppedEgoTtc) continue;
    const bool off_lane =
        m.multiple_lanes_steps[ti] || m.off_road_steps[ti] || ctx.map->in_intersection({s.x, s.y});
    for (int look : kTtcLookAhead) {
      const int at = t + look;
      if (at >= obs.steps()) break;
      const double ahead_s = look * kScoreDt;
      EgoBox moved = steps.boxes[ti];
      for (Point2& c : moved.corners) c.x += dx * ahead_s, c.y += dy * ahead_s;
      moved.centre.x += dx * ahead_s;
      moved.centre.y += dy * ahead_s;
      for (const TrackBox& track : obs.at(at)) {
        if (!near(moved, track) || collided.count(track.track)) continue;
        if (!geom::quads_intersect(moved.corners, track.corners)) continue;
        const Point2 c = centroid(track.corners);
        const bool ahead = agent_ahead(s, c);
        if (ahead || (off_lane && !agent_behind(s, c))) {
          m.ttc_event = TtcEvent{t, track.track, ahead_s, ahead};
          break;
        }
        collided.insert(track.track);
      }
      if (m.ttc_event) break;
    }
  }
  if (m.ttc_event) {
    m.ttc_v1 = 0.0;
    m.ttc = m.ttc_event->step <= kTtcV2LastStep ? 0.0 : 1.0;
  }
}

void progress_and_lane_keeping(const EgoSteps& steps, const ScoreContext& ctx, ProposalMetrics& m) {
  const map::Path& line = ctx.centerline;
  if (line.empty()) return;
  const double start = line.project(steps.boxes.front().centre);
  const double end = line.project(steps.boxes.back().centre);
  m.progress_m = std::max(0.0, end - start);

  m.lk = 1.0;
  const int required = static_cast<int>(std::ceil(kLaneWindow / kScoreDt - 1e-9));
  int run = 0, run_start = 0;
  double run_max = 0;
  for (std::size_t t = 0; t < steps.boxes.size(); ++t) {
    const Point2& c = steps.boxes[t].centre;
    if (ctx.map->in_intersection(c)) continue;
    const double deviation = line.distance(c);
    if (deviation > kLaneDeviation) {
      if (run == 0) run_start = static_cast<int>(t), run_max = 0;
      ++run;
      run_max = std::max(run_max, deviation);
    } else {
      run = 0;
    }
    if (run >= required) {
      m.lk = 0.0;
      m.lane_keeping = LaneKeepingEvent{run_start, run_max};
      return;
    }
  }
}

void comforts(const sim::EgoTrajectory& states, const ScoreContext& ctx, ProposalMetrics& m) {
  m.comfort_result =
      check_comfort(comfort_series(states, kScoreDt, ComfortVersion::V1, ctx.vehicle));
  m.comfort = m.comfort_result.comfortable ? 1.0 : 0.0;
  if (!ctx.check_history_comfort) return;
  sim::EgoTrajectory padded = ctx.history;
  padded.insert(padded.end(), states.begin(), states.end());
  m.history_comfort_result =
      check_comfort(comfort_series(padded, kScoreDt, ComfortVersion::V2, ctx.vehicle));
  // Indices into the proposal: the history's steps come first.
  for (ComfortViolation& v : m.history_comfort_result.violations)
    v.index = v.index >= ctx.history.size() ? v.index - ctx.history.size() : 0;
  m.history_comfort = m.history_comfort_result.comfortable ? 1.0 : 0.0;
}

}  // namespace

std::string_view to_string(CollisionType t) {
  switch (t) {
    case CollisionType::StoppedEgo:
      return "stopped ego";
    case CollisionType::StoppedTrack:
      return "stopped track";
    case CollisionType::ActiveFront:
      return "front";
    case CollisionType::ActiveRear:
      return "rear";
    case CollisionType::ActiveLateral:
      return "lateral";
  }
  return "?";
}

double ProposalMetrics::multiplicative_v1() const {
  return nc * dac.value_or(1.0);
}

double ProposalMetrics::multiplicative_v2() const {
  return nc * dac.value_or(1.0) * ddc.value_or(1.0) * tlc.value_or(1.0);
}

std::vector<ProposalMetrics> measure_proposals(const std::vector<sim::EgoTrajectory>& proposals,
                                               const ScoreContext& ctx) {
  const map::RoadMap& map = *ctx.map;
  const bool area = map.has_drivable_area();
  const bool lanes = map.has_lane_surfaces();
  const bool route_lanes = lanes && map.has_route();
  std::vector<ProposalMetrics> out(proposals.size());
  for (std::size_t p = 0; p < proposals.size(); ++p) {
    ProposalMetrics& m = out[p];
    const EgoSteps steps = ego_steps(proposals[p], ctx.vehicle);
    ego_areas(map, steps, area, lanes, route_lanes, m);
    no_at_fault_collisions(proposals[p], steps, ctx, m);
    if (area) drivable_area(steps, map, m);
    if (route_lanes) {
      traffic_lights(steps, ctx, m);
      driving_direction(steps, m);
    }
    progress_and_lane_keeping(steps, ctx, m);
    time_to_collision(proposals[p], steps, ctx, m);
    comforts(proposals[p], ctx, m);
  }
  return out;
}

std::vector<std::optional<double>> normalised_progress(const std::vector<ProposalMetrics>& metrics,
                                                       bool v2, double threshold) {
  std::vector<std::optional<double>> out(metrics.size());
  double best = 0;
  for (const ProposalMetrics& m : metrics) {
    if (!m.progress_m) return out;
    best = std::max(best, *m.progress_m * (v2 ? m.multiplicative_v2() : m.multiplicative_v1()));
  }
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    const double multiplicative =
        v2 ? metrics[i].multiplicative_v2() : metrics[i].multiplicative_v1();
    if (best > threshold) {
      out[i] = *metrics[i].progress_m * multiplicative / best;
    } else {
      out[i] = multiplicative == 0.0 ? 0.0 : 1.0;
    }
  }
  return out;
}

}  // namespace gw::score
