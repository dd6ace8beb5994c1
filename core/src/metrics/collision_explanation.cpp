#include "gw/metrics/collision_explanation.hpp"

#include <algorithm>
#include <cstdio>

#include "gw/metrics/planning_metrics.hpp"

namespace gw::metrics {

std::vector<PlanCollision> explain_collisions(const Scene& scene, std::size_t frame,
                                              const std::vector<Point2>& plan) {
  std::vector<PlanCollision> out;
  const auto m = evaluate_plan(scene, frame, plan);
  if (!m) return out;
  const std::vector<OrientedBox> ego = planned_ego_boxes(scene, frame, plan);
  std::vector<FutureBox> boxes;
  for (std::size_t k = 0; k < ego.size(); ++k) {
    const std::size_t first = out.size();
    ground_truth_boxes(scene, frame, k, boxes);
    for (const FutureBox& b : boxes) {
      const double depth = overlap_depth(ego[k], b.box);
      if (depth < 0) continue;
      out.push_back({static_cast<int>(k), static_cast<double>(k + 1) * scene.period, b.id, b.cls,
                     depth, !m->gt_collides[k], ego[k], b.box});
    }
    std::stable_sort(
        out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
        [](const PlanCollision& a, const PlanCollision& b) { return a.depth_m > b.depth_m; });
  }
  return out;
}

std::string describe_first_collision(const std::vector<PlanCollision>& collisions) {
  for (const PlanCollision& c : collisions) {
    if (!c.counted) continue;
    char buf[160];
    std::snprintf(buf, sizeof buf, "collides with %s #%lld at %.1f s (%.1f m deep)",
                  std::string(to_string(c.agent_class)).c_str(), static_cast<long long>(c.agent_id),
                  c.time_s, c.depth_m);
    return buf;
  }
  return "";
}

}  // namespace gw::metrics
