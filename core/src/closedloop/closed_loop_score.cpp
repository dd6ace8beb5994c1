#include "gw/closedloop/closed_loop_score.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "gw/map/path.hpp"
#include "gw/score/comfort.hpp"
#include "gw/score/ego_box.hpp"
#include "gw/score/observation.hpp"
#include "gw/score/score_reasons.hpp"
#include "gw/sim/relative_angle.hpp"
#include "gw/sim/vehicle.hpp"
#include "map/box_geometry.hpp"

namespace gw::closedloop {

namespace {

// Thresholds, each from nuPlan's devkit (see docs/closed-loop.md for the files).
constexpr double kStoppedEgo = 5e-2;          // _get_collision_type stopped_speed_threshold
constexpr double kStoppedTrack = 5e-2;        // is_track_stopped
constexpr double kDrivableTolerance = 0.3;    // drivable_area_compliance max_violation_threshold
constexpr double kDirectionHorizon = 1.0;     // driving_direction_compliance time_horizon
constexpr double kDirectionCompliance = 2.0;  // driving_direction_compliance_threshold
constexpr double kDirectionViolation = 6.0;   // driving_direction_violation_threshold
constexpr double kProgressThreshold =
    2.0;                              // ego_progress_along_expert_route score_progress_threshold
constexpr double kMinProgress = 0.2;  // ego_is_making_progress min_progress_threshold
constexpr double kTtcStep = 0.1, kTtcHorizon = 3.0, kLeastMinTtc = 0.95;
constexpr double kStoppedEgoTtc = 5e-3;  // compute_time_to_collision stopped_speed_threshold
constexpr double kMaxOverspeed = 2.23;   // speed_limit_compliance max_overspeed_value_threshold
constexpr double kWeightProgress = 5, kWeightTtc = 5, kWeightSpeed = 4, kWeightComfort = 2;

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

std::string agent_name(const SimAgent& a) {
  return std::string(to_string(a.cls)) + " #" + std::to_string(a.id);
}

ClMetricValue& at(ClosedLoopScore& s, ClMetric m) {
  return s.metrics[static_cast<std::size_t>(m)];
}

// The ego at one step as the metrics see it.
struct EgoStep {
  score::EgoBox box;
  std::vector<int> centre_lanes;  // RoadMap lane indices holding the box centre
  bool in_common_or_connected = false;
  double speed = 0;
};

bool is_vru(AgentClass c) {
  return c == AgentClass::Pedestrian || c == AgentClass::Bicycle;
}

// Lanes the centre's lanes lead to or come from, and the centre's lanes (nuPlan's
// get_timestamps_in_common_or_connected_route_objs).
bool corners_in_common_or_connected(const Scene& scene, const map::RoadMap& map,
                                    const std::vector<int>& centre, const map::Quad& corners) {
  if (centre.empty()) return false;
  std::set<std::int64_t> near;
  for (int l : centre) {
    const Lane& lane = scene.lanes[map.lanes()[static_cast<std::size_t>(l)].scene_index];
    near.insert(lane.id);
    near.insert(lane.successors.begin(), lane.successors.end());
    near.insert(lane.predecessors.begin(), lane.predecessors.end());
  }
  std::vector<int> in;
  for (const Point2& c : corners) {
    map.lanes_containing(c, in);
    const bool ok = std::any_of(in.begin(), in.end(), [&](int l) {
      return near.count(map.lanes()[static_cast<std::size_t>(l)].id) > 0;
    });
    if (!ok) return false;
  }
  return true;
}

map::Quad agent_box(const SimAgent& a) {
  return score::box_corners(a.pose, a.size.length, a.size.width);
}

std::string time_of(const ClosedLoopRun& run, int step) {
  return fmt("%.1f s", run.steps[static_cast<std::size_t>(step)].time);
}

map::Path route_path(const Scene& scene, const map::RoadMap& map) {
  std::vector<Pose> vertices;
  for (std::int64_t id : scene.route) {
    const int l = map.lane_index(id);
    if (l < 0) continue;
    for (const Pose& v : map.lanes()[static_cast<std::size_t>(l)].centerline.vertices())
      vertices.push_back(v);
  }
  return map::Path(std::move(vertices));
}

// Progress along `path` summed step by step (nuPlan's per-frame progress, on one baseline).
double progress_along(const map::Path& path, const std::vector<Point2>& centres) {
  double total = 0;
  for (std::size_t i = 1; i < centres.size(); ++i)
    total += path.project(centres[i]) - path.project(centres[i - 1]);
  return total;
}

}  // namespace

std::string_view column_name(ClMetric m) {
  static constexpr std::string_view names[] = {"nc",       "dac", "ddc",         "making_progress",
                                               "progress", "ttc", "speed_limit", "comfort"};
  return names[static_cast<int>(m)];
}

std::string_view long_name(ClMetric m) {
  static constexpr std::string_view names[] = {
      "no at-fault collision",        "drivable area compliance",
      "driving direction compliance", "making progress",
      "progress along the route",     "time to collision",
      "speed limit compliance",       "comfort"};
  return names[static_cast<int>(m)];
}

ClosedLoopScore score_run(const Scene& scene, const map::RoadMap& map, const ClosedLoopRun& run) {
  ClosedLoopScore out;
  const sim::VehicleParameters vehicle = sim::VehicleParameters::of_size(scene.ego_size);
  const std::size_t n = run.steps.size();
  const bool lanes = map.has_lane_surfaces();
  std::vector<EgoStep> ego(n);
  for (std::size_t i = 0; i < n; ++i) {
    const sim::EgoSimState& s = run.steps[i].ego;
    ego[i].box = score::ego_box(s, vehicle);
    ego[i].speed = std::hypot(s.vx, s.vy);
    if (lanes) {
      map.lanes_containing(ego[i].box.centre, ego[i].centre_lanes);
      ego[i].in_common_or_connected =
          corners_in_common_or_connected(scene, map, ego[i].centre_lanes, ego[i].box.corners);
    }
  }

  // Divergence from the log.
  out.divergence.resize(n);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& e = run.steps[i].ego;
    out.divergence[i] = std::hypot(e.x - run.logged_ego[i].x, e.y - run.logged_ego[i].y);
    sum += out.divergence[i];
    out.divergence_max = std::max(out.divergence_max, out.divergence[i]);
  }
  out.divergence_mean = n ? sum / static_cast<double>(n) : 0.0;

  // No at-fault collisions (no_ego_at_fault_collisions.py).
  std::set<std::int64_t> collided;
  std::vector<char> at_fault_step(n, 0);
  int vru = 0, vehicles = 0, objects = 0;
  ClMetricValue& nc = at(out, ClMetric::NoAtFaultCollisions);
  for (std::size_t i = 0; i < n; ++i) {
    const sim::EgoSimState& s = run.steps[i].ego;
    for (const SimAgent& a : run.steps[i].agents) {
      if (collided.count(a.id)) continue;
      const map::Quad box = agent_box(a);
      if (!geom::quads_intersect(ego[i].box.corners, box)) continue;
      collided.insert(a.id);
      const bool stopped_track = is_static_class(a.cls) || a.speed() <= kStoppedTrack;
      std::string type;
      bool fault = false;
      if (ego[i].speed <= kStoppedEgo) {
        type = "the ego stopped";
      } else if (stopped_track) {
        type = "into a stopped " + std::string(to_string(a.cls));
        fault = true;
      } else if (sim::agent_behind(s.x, s.y, s.heading, {a.pose.x, a.pose.y})) {
        type = "from behind";
      } else if (geom::box_segment_distance(box, ego[i].box.corners[0], ego[i].box.corners[3]) ==
                 0) {
        type = "front";
        fault = true;
      } else {
        type = "lateral";
        fault = !ego[i].in_common_or_connected;
        if (fault) type += ", the ego between lanes or off them";
      }
      const std::string what = "collision with " + agent_name(a) + " at " +
                               time_of(run, static_cast<int>(i)) + " (" + type + ")";
      if (!fault) continue;
      at_fault_step[i] = 1;
      (is_static_class(a.cls) ? objects : is_vru(a.cls) ? vru : vehicles) += 1;
      out.infractions.push_back(
          {static_cast<int>(i), ClMetric::NoAtFaultCollisions, "at-fault " + what});
      if (nc.step < 0) {
        nc.step = static_cast<int>(i);
        nc.why = "at-fault " + what;
      }
    }
  }
  const auto count_score = [](int count, int allowed) {
    return std::max(0.0, 1.0 - static_cast<double>(count) / (allowed + 1));
  };
  nc.value = (vru + vehicles + objects == 0)
                 ? 1.0
                 : count_score(vru, 0) * count_score(vehicles, 0) * count_score(objects, 1);

  // Drivable area compliance (drivable_area_compliance.py).
  ClMetricValue& dac = at(out, ClMetric::DrivableArea);
  if (!map.has_drivable_area()) {
    dac.why = "n/a: the scene has no drivable area";
  } else {
    dac.value = 1.0;
    std::vector<int> in;
    static constexpr const char* kCorner[] = {"front-left", "rear-left", "rear-right",
                                              "front-right"};
    for (std::size_t i = 0; i<n&& * dac.value> 0; ++i) {
      for (int c = 0; c < 4; ++c) {
        const Point2& p = ego[i].box.corners[static_cast<std::size_t>(c)];
        if (lanes) {
          map.lanes_containing(p, in);
          if (!in.empty()) continue;
        }
        if (map.in_drivable_area(p)) continue;
        const double d = map.distance_to_drivable_area(p);
        if (d < kDrivableTolerance) continue;
        dac.value = 0.0;
        dac.step = static_cast<int>(i);
        dac.why = std::string(kCorner[c]) + " corner " + fmt("%.2f m", d) +
                  " off the drivable area at " + time_of(run, static_cast<int>(i)) +
                  " (tolerance 0.3 m)";
        out.infractions.push_back({static_cast<int>(i), ClMetric::DrivableArea, dac.why});
        break;
      }
    }
  }

  // Driving direction compliance (driving_direction_compliance.py).
  ClMetricValue& ddc = at(out, ClMetric::DrivingDirection);
  if (!lanes) {
    ddc.why = "n/a: the scene's lanes have no surfaces";
  } else {
    std::vector<double> step_progress(n, 0.0);
    int prev_lane = -1;
    std::optional<double> prev_distance;
    for (std::size_t i = 0; i < n; ++i) {
      if (ego[i].centre_lanes.empty()) continue;
      const int l = ego[i].centre_lanes.front();
      const double d =
          map.lanes()[static_cast<std::size_t>(l)].centerline.project(ego[i].box.centre);
      if (l == prev_lane) {
        step_progress[i] = prev_distance && d != 0 ? d - *prev_distance : 0.0;
        prev_distance = d;
      } else {
        prev_lane = l;
        prev_distance.reset();
      }
    }
    const int horizon = static_cast<int>(kDirectionHorizon / kStepDt);
    double worst = 0;
    int worst_step = -1;
    for (std::size_t i = 0; i < n; ++i) {
      double window = 0;
      for (std::size_t j = i >= static_cast<std::size_t>(horizon) ? i - horizon : 0; j <= i; ++j)
        window += step_progress[j];
      if (window < worst) {
        worst = window;
        worst_step = static_cast<int>(i);
      }
    }
    const double against = -worst;
    ddc.value = against < kDirectionCompliance ? 1.0 : against < kDirectionViolation ? 0.5 : 0.0;
    if (*ddc.value < 1) {
      ddc.step = worst_step;
      ddc.why = "drives " + fmt("%.1f m", against) + " against its lane within 1 s, by " +
                time_of(run, worst_step);
      out.infractions.push_back({worst_step, ClMetric::DrivingDirection, ddc.why});
    }
  }

  // Progress along the expert's route and making progress (ego_progress_along_expert_route.py,
  // ego_is_making_progress.py).
  ClMetricValue& prog = at(out, ClMetric::Progress);
  ClMetricValue& making = at(out, ClMetric::MakingProgress);
  const map::Path route = map.has_route() ? route_path(scene, map) : map::Path();
  if (route.empty()) {
    prog.why = making.why = "n/a: the scene has no route through its lanes";
  } else {
    std::vector<Point2> ego_centres, expert_centres;
    const double ahead = vehicle.rear_axle_to_center();
    for (std::size_t i = 0; i < n; ++i) {
      ego_centres.push_back(ego[i].box.centre);
      const Pose& l = run.logged_ego[i];
      expert_centres.push_back({l.x + ahead * std::cos(l.yaw), l.y + ahead * std::sin(l.yaw)});
    }
    out.progress_m = progress_along(route, ego_centres);
    out.expert_progress_m = progress_along(route, expert_centres);
    if (out.expert_progress_m < kProgressThreshold) {
      // nuPlan's ratio is then ego / 2 m, which fails any planner that waits as the log did;
      // its scenario filters leave such scenarios out, so they say nothing here.
      prog.why = making.why = "n/a: the logged ego moves " + fmt("%.1f m", out.expert_progress_m) +
                              " along the route (under 2 m: nuPlan leaves such scenarios out)";
    } else {
      const double ratio = std::min(1.0, std::max(0.0, out.progress_m / out.expert_progress_m));
      prog.value = ratio;
      if (ratio < 1)
        prog.why = "progress " + fmt("%.1f m", out.progress_m) + ", the log " +
                   fmt("%.1f m", out.expert_progress_m);
      making.value = ratio >= kMinProgress ? 1.0 : 0.0;
      if (*making.value < 1) {
        making.why = "not making progress: " + fmt("%.0f %%", 100 * ratio) +
                     " of the log's progress (at least 20 %)";
        out.infractions.push_back({static_cast<int>(n) - 1, ClMetric::MakingProgress, making.why});
      }
    }
  }

  // Time to collision within bound (time_to_collision_within_bound.py).
  ClMetricValue& ttc = at(out, ClMetric::Ttc);
  out.min_ttc = std::numeric_limits<double>::infinity();
  {
    std::set<std::int64_t> gone;
    const int projections =
        static_cast<int>(std::ceil(kTtcHorizon / kTtcStep - 1e-9)) - 1;  // 0.1 .. 2.9
    for (std::size_t i = 0; i < n; ++i) {
      const sim::EgoSimState& s = run.steps[i].ego;
      double t_here = std::numeric_limits<double>::infinity();
      std::string with;
      if (at_fault_step[i]) {
        t_here = 0;
        with = "an at-fault collision";
      } else if (ego[i].speed > kStoppedEgoTtc) {
        const bool loose = !ego[i].in_common_or_connected || map.in_intersection({s.x, s.y});
        const double edx = std::cos(s.heading) * ego[i].speed * kTtcStep;
        const double edy = std::sin(s.heading) * ego[i].speed * kTtcStep;
        for (const SimAgent& a : run.steps[i].agents) {
          if (gone.count(a.id)) continue;
          const Point2 c{a.pose.x, a.pose.y};
          const bool ahead = sim::agent_ahead(s.x, s.y, s.heading, c);
          if (!(ahead || (loose && !sim::agent_behind(s.x, s.y, s.heading, c)))) continue;
          const double speed = is_static_class(a.cls) ? 0.0 : a.speed();
          const double adx = std::cos(a.pose.yaw) * speed * kTtcStep;
          const double ady = std::sin(a.pose.yaw) * speed * kTtcStep;
          const double reach = ego[i].box.radius + 0.5 * std::hypot(a.size.length, a.size.width) +
                               (ego[i].speed + speed) * kTtcHorizon;
          if (std::hypot(c.x - ego[i].box.centre.x, c.y - ego[i].box.centre.y) > reach) continue;
          const map::Quad box = agent_box(a);
          for (int k = 1; k <= projections && k * kTtcStep < t_here; ++k) {
            map::Quad e = ego[i].box.corners, b = box;
            for (auto& p : e) p = {p.x + k * edx, p.y + k * edy};
            for (auto& p : b) p = {p.x + k * adx, p.y + k * ady};
            if (geom::quads_intersect(e, b)) {
              t_here = k * kTtcStep;
              with = agent_name(a);
              break;
            }
          }
        }
      }
      if (t_here < out.min_ttc) {
        out.min_ttc = t_here;
        if (t_here < kLeastMinTtc && ttc.step < 0) {
          ttc.step = static_cast<int>(i);
          ttc.why = "TTC " + fmt("%.1f s", t_here) + " to " + with + " at " +
                    time_of(run, static_cast<int>(i)) + " (bound 0.95 s)";
          out.infractions.push_back({static_cast<int>(i), ClMetric::Ttc, ttc.why});
        }
      }
      for (const SimAgent& a : run.steps[i].agents) {
        if (collided.count(a.id) && geom::quads_intersect(ego[i].box.corners, agent_box(a)))
          gone.insert(a.id);
      }
    }
    ttc.value = out.min_ttc < kLeastMinTtc ? 0.0 : 1.0;
  }

  // Speed limit compliance (speed_limit_compliance.py).
  ClMetricValue& speed = at(out, ClMetric::SpeedLimit);
  {
    double over_sum = 0, worst = 0;
    int worst_step = -1;
    bool any_limit = false;
    for (std::size_t i = 0; i < n && lanes; ++i) {
      if (ego[i].centre_lanes.empty()) continue;
      const map::LaneShape& l = map.lanes()[static_cast<std::size_t>(ego[i].centre_lanes.front())];
      std::vector<std::optional<double>> limits;
      if (!l.intersection) {
        limits.push_back(l.speed_limit);
      } else {
        const Lane& lane = scene.lanes[l.scene_index];
        for (const auto* ids : {&lane.successors, &lane.predecessors}) {
          for (std::int64_t id : *ids) {
            const int j = map.lane_index(id);
            if (j >= 0) limits.push_back(map.lanes()[static_cast<std::size_t>(j)].speed_limit);
          }
        }
      }
      if (limits.empty() ||
          std::any_of(limits.begin(), limits.end(), [](const auto& v) { return !v || *v <= 0; }))
        continue;
      any_limit = true;
      double limit = 0;
      for (const auto& v : limits) limit = std::max(limit, *v);
      const double over = ego[i].speed - limit;
      if (over > 0) {
        over_sum += over;
        if (over > worst) {
          worst = over;
          worst_step = static_cast<int>(i);
        }
      }
    }
    const double duration = n > 1 ? static_cast<double>(n - 1) * kStepDt : 0.0;
    speed.value = over_sum <= 0 || duration <= 0
                      ? 1.0
                      : std::max(0.0, 1.0 - over_sum * kStepDt / (kMaxOverspeed * duration));
    if (!any_limit) speed.why = "no lane under the ego has a speed limit: counted as compliant";
    if (worst_step >= 0) {
      speed.step = worst_step;
      speed.why = fmt("%.1f m/s", worst) + " over the speed limit at " + time_of(run, worst_step);
      out.infractions.push_back({worst_step, ClMetric::SpeedLimit, speed.why});
    }
  }

  // Comfort (ego_is_comfortable.py: the bounds NAVSIM v2's history comfort ported).
  ClMetricValue& comfort = at(out, ClMetric::Comfort);
  {
    sim::EgoTrajectory states;
    for (const WorldState& w : run.steps) states.push_back(w.ego);
    if (states.size() < 3) {
      comfort.value = 1.0;
    } else {
      const score::ComfortResult r = score::check_comfort(
          score::comfort_series(states, kStepDt, score::ComfortVersion::V2, vehicle));
      comfort.value = r.comfortable ? 1.0 : 0.0;
      if (!r.comfortable && !r.violations.empty()) {
        comfort.step = static_cast<int>(r.violations.front().index);
        comfort.why = score::comfort_reason(r.violations.front());
        out.infractions.push_back({comfort.step, ClMetric::Comfort, comfort.why});
      }
    }
  }

  // CLS: the multipliers times the weighted mean of the rest, over what the scene can say.
  double product = 1, weighted = 0, weights = 0;
  for (ClMetric m : {ClMetric::NoAtFaultCollisions, ClMetric::DrivableArea,
                     ClMetric::DrivingDirection, ClMetric::MakingProgress})
    product *= out[m].value.value_or(1.0);
  for (const auto& [m, w] :
       {std::pair{ClMetric::Progress, kWeightProgress}, std::pair{ClMetric::Ttc, kWeightTtc},
        std::pair{ClMetric::SpeedLimit, kWeightSpeed},
        std::pair{ClMetric::Comfort, kWeightComfort}}) {
    if (!out[m].value) continue;
    weighted += w * *out[m].value;
    weights += w;
  }
  if (weights > 0) out.cls = product * weighted / weights;
  std::sort(out.infractions.begin(), out.infractions.end(),
            [](const Infraction& a, const Infraction& b) { return a.step < b.step; });
  return out;
}

}  // namespace gw::closedloop
