#include "recorder.hpp"

#include <cmath>
#include <map>

#include "detection_noise.hpp"
#include "gw/driving_command.hpp"
#include "quantize.hpp"

namespace gw::gen {

namespace {

struct Sample {
  std::vector<AgentSnapshot> agents;
  double ax = 0, ay = 0;
};

}  // namespace

Scene record_scene(Simulation& sim, const RecordingSpec& spec, std::vector<MapElement> map,
                   RoadGraph graph, double warmup) {
  const int total = spec.frames + spec.future_steps;
  const int steps_per_period = static_cast<int>(std::lround(spec.period / sim.dt));
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(total));
  const int warm_steps = static_cast<int>(std::lround(warmup / sim.dt));
  for (int i = -warm_steps; i < total * steps_per_period; ++i) {
    if (i >= 0 && i % steps_per_period == 0) {
      samples.push_back({sim.snapshot(), sim.ego_accel_x, sim.ego_accel_y});
    }
    sim.step(i * sim.dt);
  }

  auto find = [&](int k, std::int64_t id) -> const AgentSnapshot* {
    if (k >= static_cast<int>(samples.size())) return nullptr;
    for (const auto& a : samples[static_cast<std::size_t>(k)].agents) {
      if (a.id == id) return &a;
    }
    return nullptr;
  };
  auto future_of = [&](int k, std::int64_t id) {
    std::vector<Pose> f;
    for (int j = 1; j <= spec.future_steps; ++j) {
      const AgentSnapshot* a = find(k + j, id);
      if (!a) break;
      f.push_back(quantize(a->pose));
    }
    return f;
  };

  Scene scene;
  scene.name = spec.name;
  scene.description = spec.description;
  scene.source = "gwdebug scenario generator";
  scene.provenance = spec.provenance;
  scene.period = spec.period;
  scene.future_steps = spec.future_steps;
  scene.ego_size = spec.ego_size;
  scene.map = std::move(map);
  const auto quantize_points = [](std::vector<Point2>& pts) {
    for (auto& p : pts) p = {quantize(p.x, 1e-3), quantize(p.y, 1e-3)};
  };
  for (auto& m : scene.map) quantize_points(m.points);
  scene.drivable_area = std::move(graph.drivable_area);
  scene.lanes = std::move(graph.lanes);
  scene.route = std::move(graph.route);
  for (auto& a : scene.drivable_area) quantize_points(a.polygon);
  for (auto& l : scene.lanes) {
    quantize_points(l.centerline);
    quantize_points(l.left_boundary);
    quantize_points(l.right_boundary);
    quantize_points(l.polygon);
  }
  for (int k = 0; k < spec.frames; ++k) {
    const Sample& smp = samples[static_cast<std::size_t>(k)];
    const AgentSnapshot* ego = nullptr;
    for (const auto& a : smp.agents) {
      if (a.ego) ego = &a;
    }
    Frame f;
    f.timestamp = quantize(k * spec.period, 1e-6);
    f.ego.pose = quantize(ego->pose);
    f.ego.vx = quantize(ego->vx, 1e-3);
    f.ego.vy = quantize(ego->vy, 1e-3);
    f.ego.ax = quantize(smp.ax, 1e-3);
    f.ego.ay = quantize(smp.ay, 1e-3);
    f.ego.future = future_of(k, ego->id);
    f.command = derive_command(f.ego.pose, f.ego.future);
    for (const auto& a : smp.agents) {
      if (a.ego) continue;
      if (std::hypot(a.pose.x - ego->pose.x, a.pose.y - ego->pose.y) > spec.perception_range)
        continue;
      AgentState s;
      s.id = a.id;
      s.cls = a.cls;
      s.size = {quantize(a.size.length, 1e-3), quantize(a.size.width, 1e-3),
                quantize(a.size.height, 1e-3)};
      s.pose = quantize(a.pose);
      s.vx = quantize(a.vx, 1e-3);
      s.vy = quantize(a.vy, 1e-3);
      s.future = future_of(k, a.id);
      f.agents.push_back(std::move(s));
    }
    for (const SignalHead& head : sim.signal_heads) {
      const SignalState state = head.state_at(k * spec.period);
      f.signals.push_back({head.stop_line_id, state});
      for (std::int64_t lane : head.lane_ids) f.signals.push_back({lane, state});
    }
    scene.frames.push_back(std::move(f));
  }
  if (spec.detections) apply_detection_noise(scene, *spec.detections);
  return scene;
}

}  // namespace gw::gen
