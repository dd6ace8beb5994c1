#include "detection_noise.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quantize.hpp"
#include "rng.hpp"

namespace gw::gen {

namespace {

double detection_score(Rng& rng, double distance) {
  return quantize(std::clamp(0.97 - 0.005 * distance + rng.normal(0, 0.04), 0.35, 1.0), 1e-3);
}

AgentClass false_positive_class(Rng& rng) {
  const double u = rng.uniform();
  if (u < 0.4) return AgentClass::Car;
  if (u < 0.7) return AgentClass::Pedestrian;
  if (u < 0.85) return AgentClass::TrafficCone;
  return AgentClass::Other;
}

BoxSize false_positive_size(AgentClass cls, Rng& rng) {
  switch (cls) {
    case AgentClass::Car:
      return {quantize(rng.uniform(3.5, 5.0), 1e-3), quantize(rng.uniform(1.6, 2.0), 1e-3), 1.5};
    case AgentClass::Pedestrian:
      return {0.6, 0.6, 1.7};
    case AgentClass::TrafficCone:
      return {0.4, 0.4, 0.7};
    default:
      return {quantize(rng.uniform(0.5, 2.0), 1e-3), quantize(rng.uniform(0.5, 1.5), 1e-3), 1.0};
  }
}

void jitter(AgentState& a, const DetectionNoise& n, Rng& rng) {
  a.pose =
      quantize(Pose{a.pose.x + rng.normal(0, n.position_sd),
                    a.pose.y + rng.normal(0, n.position_sd), a.pose.yaw + rng.normal(0, n.yaw_sd)});
  a.vx = quantize(a.vx + rng.normal(0, n.velocity_sd), 1e-3);
  a.vy = quantize(a.vy + rng.normal(0, n.velocity_sd), 1e-3);
}

}  // namespace

void apply_detection_noise(Scene& scene, const DetectionNoise& n) {
  Rng rng(n.seed);
  std::int64_t next_id = 0;
  for (const Frame& f : scene.frames) {
    for (const AgentState& a : f.agents) next_id = std::max(next_id, a.id);
  }
  next_id = (next_id / 1000 + 1) * 1000;  // false positives get ids of their own, from a round one
  const std::int64_t first_false_positive = next_id;
  for (std::size_t k = 0; k < scene.frames.size(); ++k) {
    Frame& f = scene.frames[k];
    for (AgentState& a : f.agents) {
      if (a.id >= first_false_positive) continue;  // placed by an earlier frame
      jitter(a, n, rng);
      a.score = detection_score(rng, std::hypot(a.pose.x - f.ego.pose.x, a.pose.y - f.ego.pose.y));
    }
    // A Poisson number of new false positives per frame, each held for 1 to 3 frames.
    const double p_new = n.false_positives_per_frame / 8.0;
    for (int trial = 0; trial < 8; ++trial) {
      if (!rng.chance(p_new)) continue;
      const double r = rng.uniform(6, n.false_positive_range);
      const double bearing = rng.uniform(-std::numbers::pi, std::numbers::pi);
      AgentState fp;
      fp.id = next_id++;
      fp.cls = false_positive_class(rng);
      fp.size = false_positive_size(fp.cls, rng);
      const Pose at{f.ego.pose.x + r * std::cos(bearing), f.ego.pose.y + r * std::sin(bearing),
                    rng.uniform(-std::numbers::pi, std::numbers::pi)};
      const int life = rng.integer(1, 3);
      for (std::size_t j = k; j < std::min(scene.frames.size(), k + life); ++j) {
        AgentState copy = fp;
        copy.pose = quantize(Pose{at.x + rng.normal(0, 0.3), at.y + rng.normal(0, 0.3), at.yaw});
        copy.score = quantize(rng.uniform(0.05, 0.4), 1e-3);
        scene.frames[j].agents.push_back(copy);
      }
    }
  }
}

}  // namespace gw::gen
