#include "gw/closedloop/log_replay.hpp"

#include <cmath>
#include <unordered_map>

#include "gw/sim/ego_state.hpp"

namespace gw::closedloop {

double SimAgent::speed() const {
  return std::hypot(vx, vy);
}

EgoState scene_ego(const sim::EgoSimState& e) {
  const double c = std::cos(e.heading), s = std::sin(e.heading);
  EgoState out;
  out.pose = {e.x, e.y, e.heading};
  out.vx = c * e.vx - s * e.vy;
  out.vy = s * e.vx + c * e.vy;
  out.ax = c * e.ax - s * e.ay;
  out.ay = s * e.ax + c * e.ay;
  return out;
}

AgentState scene_agent(const SimAgent& a) {
  AgentState s;
  s.id = a.id;
  s.cls = a.cls;
  s.size = a.size;
  s.pose = a.pose;
  s.vx = a.vx;
  s.vy = a.vy;
  return s;
}

namespace {

Pose lerp(const Pose& a, const Pose& b, double u) {
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y),
          sim::normalize_angle(a.yaw + u * sim::normalize_angle(b.yaw - a.yaw))};
}

SimAgent sim_agent(const AgentState& a) {
  return {a.id, a.cls, a.size, a.pose, a.vx, a.vy, AgentMotion::Log};
}

// The keyframe at or before `time` and how far towards the next one it lies.
struct Bracket {
  std::size_t k = 0;
  double u = 0;
};

Bracket bracket(const Scene& s, double time) {
  const double f = time / s.period;
  auto k = static_cast<std::size_t>(std::max(0.0, std::floor(f + 1e-9)));
  double u = f - static_cast<double>(k);
  if (u < 1e-9) u = 0;
  return {k, u};
}

}  // namespace

double LogReplay::duration() const {
  return scene_.frames.empty() ? 0.0
                               : static_cast<double>(scene_.frames.size() - 1) * scene_.period;
}

std::vector<SimAgent> LogReplay::agents_at(double time) const {
  std::vector<SimAgent> out;
  if (scene_.frames.empty() || time < -1e-9 || time > duration() + 1e-9) return out;
  const Bracket b = bracket(scene_, time);
  const Frame& f0 = scene_.frames[std::min(b.k, scene_.frames.size() - 1)];
  if (b.u == 0 || b.k + 1 >= scene_.frames.size()) {
    for (const AgentState& a : f0.agents) out.push_back(sim_agent(a));
    return out;
  }
  const Frame& f1 = scene_.frames[b.k + 1];
  std::unordered_map<std::int64_t, const AgentState*> next;
  next.reserve(f1.agents.size());
  for (const AgentState& a : f1.agents) next.emplace(a.id, &a);
  for (const AgentState& a : f0.agents) {
    const auto it = next.find(a.id);
    if (it == next.end()) continue;
    const AgentState& n = *it->second;
    SimAgent s = sim_agent(a);
    s.pose = lerp(a.pose, n.pose, b.u);
    s.vx = a.vx + b.u * (n.vx - a.vx);
    s.vy = a.vy + b.u * (n.vy - a.vy);
    out.push_back(s);
  }
  return out;
}

Pose LogReplay::ego_at(double time) const {
  if (scene_.frames.empty()) return {};
  if (time <= 0) return scene_.frames.front().ego.pose;
  if (time >= duration()) return scene_.frames.back().ego.pose;
  const Bracket b = bracket(scene_, time);
  if (b.u == 0 || b.k + 1 >= scene_.frames.size()) return scene_.frames[b.k].ego.pose;
  return lerp(scene_.frames[b.k].ego.pose, scene_.frames[b.k + 1].ego.pose, b.u);
}

Pose LogReplay::ego_extrapolated(double time) const {
  if (time <= duration() || scene_.frames.size() < 2) return ego_at(time);
  const Pose& a = scene_.frames[scene_.frames.size() - 2].ego.pose;
  const Pose& b = scene_.frames.back().ego.pose;
  const double u = (time - duration()) / scene_.period;
  return {b.x + u * (b.x - a.x), b.y + u * (b.y - a.y),
          sim::normalize_angle(b.yaw + u * sim::normalize_angle(b.yaw - a.yaw))};
}

}  // namespace gw::closedloop
