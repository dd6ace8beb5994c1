#include "agent_picking.hpp"

#include <algorithm>

namespace gw::viewer {

namespace {

std::optional<Eigen::Vector2f> on_screen(const AgentState& a, const Camera& camera, int width,
                                         int height) {
  return camera.project(
      Eigen::Vector3f(static_cast<float>(a.pose.x), static_cast<float>(a.pose.y), 0.5f), width,
      height);
}

}  // namespace

std::optional<std::int64_t> agent_at(const Frame& frame, const Camera& camera, int width,
                                     int height, float x, float y, float reach) {
  float best = reach * reach;
  std::optional<std::int64_t> pick;
  for (const AgentState& a : frame.agents) {
    const auto p = on_screen(a, camera, width, height);
    if (!p) continue;
    const float d = (p->x() - x) * (p->x() - x) + (p->y() - y) * (p->y() - y);
    if (d < best) {
      best = d;
      pick = a.id;
    }
  }
  return pick;
}

std::set<std::int64_t> agents_in_rect(const Frame& frame, const Camera& camera, int width,
                                      int height, float x0, float y0, float x1, float y1) {
  const float lx = std::min(x0, x1), hx = std::max(x0, x1);
  const float ly = std::min(y0, y1), hy = std::max(y0, y1);
  std::set<std::int64_t> out;
  for (const AgentState& a : frame.agents) {
    const auto p = on_screen(a, camera, width, height);
    if (p && p->x() >= lx && p->x() <= hx && p->y() >= ly && p->y() <= hy) out.insert(a.id);
  }
  return out;
}

}  // namespace gw::viewer
