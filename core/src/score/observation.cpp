#include "gw/score/observation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "map/geometry.hpp"

namespace gw::score {

namespace {

double short_way(double from, double to) {
  return std::atan2(std::sin(to - from), std::cos(to - from));
}

TrackBox track_box(int track, const Pose& centre, const BoxSize& size) {
  TrackBox b;
  b.track = track;
  b.corners = box_corners(centre, size.length, size.width);
  b.centre = {centre.x, centre.y};
  b.radius = 0.5 * std::hypot(size.length, size.width);
  return b;
}

// One keyframe of the log: the agents' poses and sizes by id.
struct Keyframe {
  struct Entry {
    Pose pose;
    BoxSize size;
    const AgentState* agent;  // for the class and the first-seen velocity
    bool from_frame;          // else from the current frame's recorded future
  };
  std::map<std::int64_t, Entry> agents;
  const std::vector<Signal>* signals = nullptr;
};

std::vector<Keyframe> keyframes(const Scene& scene, std::size_t frame, int count) {
  std::vector<Keyframe> out(static_cast<std::size_t>(count));
  const Frame& now = scene.frames[frame];
  const std::vector<Signal>* last_signals = &now.signals;
  for (int j = 0; j < count; ++j) {
    Keyframe& k = out[static_cast<std::size_t>(j)];
    const std::size_t index = frame + static_cast<std::size_t>(j);
    if (index < scene.frames.size()) {
      const Frame& f = scene.frames[index];
      for (const AgentState& a : f.agents) k.agents[a.id] = {a.pose, a.size, &a, true};
      last_signals = &f.signals;
    } else {
      for (const AgentState& a : now.agents) {
        if (static_cast<int>(a.future.size()) >= j)
          k.agents[a.id] = {a.future[j - 1], a.size, &a, false};
      }
    }
    k.signals = last_signals;
  }
  return out;
}

std::vector<int> red_route_lanes(const std::vector<Signal>& signals, const map::RoadMap& map) {
  std::vector<int> red;
  for (const Signal& s : signals) {
    if (s.state != SignalState::Red) continue;
    const int lane = map.lane_index(s.map_id);
    if (lane >= 0 && map.lanes()[static_cast<std::size_t>(lane)].on_route) red.push_back(lane);
  }
  return red;
}

}  // namespace

bool is_agent_class(AgentClass c) {
  return !is_static_class(c);
}

map::Quad box_corners(const Pose& centre, double length, double width) {
  const double c = std::cos(centre.yaw), s = std::sin(centre.yaw);
  const double hl = length / 2, hw = width / 2;
  const auto at = [&](double lon, double lat) {
    return Point2{centre.x + lon * c - lat * s, centre.y + lon * s + lat * c};
  };
  return {at(hl, hw), at(-hl, hw), at(-hl, -hw), at(hl, -hw)};
}

Observation log_observation(const Scene& scene, std::size_t frame, const map::RoadMap& map) {
  Observation obs;
  const double period = scene.period;
  const double horizon = kObservationPoses * kScoreDt;
  const int count = static_cast<int>(std::ceil(horizon / period - 1e-9)) + 1;
  const std::vector<Keyframe> keys = keyframes(scene, frame, count);

  std::map<std::int64_t, int> track_of;
  const auto track_index = [&](std::int64_t id, const Keyframe::Entry& e) {
    const auto it = track_of.find(id);
    if (it != track_of.end()) return it->second;
    TrackInfo info;
    info.id = id;
    info.cls = e.agent->cls;
    info.is_agent = is_agent_class(e.agent->cls);
    info.first_speed = std::hypot(e.agent->vx, e.agent->vy);
    info.first_heading = e.pose.yaw;
    obs.tracks.push_back(info);
    const int index = static_cast<int>(obs.tracks.size()) - 1;
    track_of.emplace(id, index);
    return index;
  };

  obs.maps.resize(kObservationPoses + 1);
  obs.map_of_step.resize(kObservationPoses + 1);
  obs.red_lanes.resize(kObservationPoses + 1);
  for (int t = 0; t <= kObservationPoses; ++t) {
    obs.map_of_step[static_cast<std::size_t>(t)] = t;
    const double time = t * kScoreDt;
    const int j = std::min(static_cast<int>(std::floor(time / period + 1e-9)), count - 1);
    const double frac = time / period - j;
    const Keyframe& a = keys[static_cast<std::size_t>(j)];
    obs.red_lanes[static_cast<std::size_t>(t)] = red_route_lanes(*a.signals, map);
    auto& boxes = obs.maps[static_cast<std::size_t>(t)];
    if (frac < 1e-9 || j + 1 >= count) {
      if (frac >= 1e-9) continue;  // past the last keyframe
      for (const auto& [id, e] : a.agents)
        boxes.push_back(track_box(track_index(id, e), e.pose, e.size));
      continue;
    }
    const Keyframe& b = keys[static_cast<std::size_t>(j) + 1];
    for (const auto& [id, ea] : a.agents) {
      const auto it = b.agents.find(id);
      if (it == b.agents.end()) continue;
      const Pose& pb = it->second.pose;
      const Pose p{ea.pose.x + frac * (pb.x - ea.pose.x), ea.pose.y + frac * (pb.y - ea.pose.y),
                   ea.pose.yaw + frac * short_way(ea.pose.yaw, pb.yaw)};
      boxes.push_back(track_box(track_index(id, ea), p, ea.size));
    }
  }
  return obs;
}

Observation constant_velocity_observation(const Scene& scene, std::size_t frame,
                                          const map::RoadMap& map, const map::Quad& ego_box,
                                          const Point2& ego_centre) {
  constexpr double kMapRadius = 50.0;  // pdm_closed_planner.yaml map_radius
  constexpr int kVehicles = 50, kPedestrians = 25, kBicycles = 10,
                kStatic = 50;  // PDMObjectManager
  constexpr int kSampleResolution = 2;
  const Frame& f = scene.frames[frame];

  struct Candidate {
    const AgentState* agent;
    double distance;
  };
  std::vector<Candidate> vehicles, pedestrians, bicycles, statics;
  for (const AgentState& a : f.agents) {
    const double d = std::hypot(a.pose.x - ego_centre.x, a.pose.y - ego_centre.y);
    if (d > kMapRadius) continue;
    auto& list = !is_agent_class(a.cls)            ? statics
                 : a.cls == AgentClass::Pedestrian ? pedestrians
                 : a.cls == AgentClass::Bicycle    ? bicycles
                                                   : vehicles;
    list.push_back({&a, d});
  }
  std::vector<const AgentState*> kept_dynamic, kept_static;
  const auto keep = [](std::vector<Candidate>& list, int cap, std::vector<const AgentState*>& out) {
    std::stable_sort(list.begin(), list.end(), [](const Candidate& x, const Candidate& y) {
      return x.distance < y.distance;
    });
    for (std::size_t i = 0; i < list.size() && static_cast<int>(i) < cap; ++i)
      out.push_back(list[i].agent);
  };
  keep(vehicles, kVehicles, kept_dynamic);
  keep(pedestrians, kPedestrians, kept_dynamic);
  keep(bicycles, kBicycles, kept_dynamic);
  keep(statics, kStatic, kept_static);

  Observation obs;
  struct Moving {
    int track;
    Pose pose;
    BoxSize size;
    double dx, dy;
  };
  std::vector<Moving> moving;
  const auto add_track = [&](const AgentState& a) {
    TrackInfo info;
    info.id = a.id;
    info.cls = a.cls;
    info.is_agent = is_agent_class(a.cls);
    info.first_speed = std::hypot(a.vx, a.vy);
    info.first_heading = a.pose.yaw;
    obs.tracks.push_back(info);
    return static_cast<int>(obs.tracks.size()) - 1;
  };
  for (const AgentState* a : kept_static) moving.push_back({add_track(*a), a->pose, a->size, 0, 0});
  for (const AgentState* a : kept_dynamic) {
    const double speed = std::hypot(a->vx, a->vy);
    const double velocity_angle = std::atan2(a->vy, a->vx);
    const bool forward = std::abs(short_way(velocity_angle, a->pose.yaw)) < std::numbers::pi / 2;
    const double heading = forward ? a->pose.yaw : a->pose.yaw + std::numbers::pi;
    moving.push_back(
        {add_track(*a), a->pose, a->size, std::cos(heading) * speed, std::sin(heading) * speed});
  }

  const std::vector<int> red = red_route_lanes(f.signals, map);
  for (int sample = 0; sample <= kObservationPoses; sample += kSampleResolution) {
    const double dt = sample * kScoreDt;
    std::vector<TrackBox> boxes;
    for (const Moving& m : moving) {
      TrackBox b = track_box(m.track, m.pose, m.size);
      for (Point2& c : b.corners) c.x += m.dx * dt, c.y += m.dy * dt;
      b.centre.x += m.dx * dt;
      b.centre.y += m.dy * dt;
      boxes.push_back(b);
    }
    obs.maps.push_back(std::move(boxes));
  }
  const int steps = kObservationPoses + kSampleResolution;
  for (int t = 0; t < steps; ++t) {
    obs.map_of_step.push_back(
        std::min(t / kSampleResolution, static_cast<int>(obs.maps.size()) - 1));
    obs.red_lanes.push_back(red);
  }

  // What the ego already overlaps now is ignored from then on; a red light only when the ego is
  // wholly inside its lane.
  for (const TrackBox& b : obs.maps.front()) {
    if (geom::quads_intersect(ego_box, b.corners)) obs.collided.insert(b.track);
  }
  for (int lane : red) {
    if (map.quad_within_lane(ego_box, lane)) obs.ignored_red_lanes.insert(lane);
  }
  return obs;
}

}  // namespace gw::score
