#include "gw/eval/frame_result.hpp"

#include <cmath>

#include "gw/metrics/collision_explanation.hpp"

namespace gw::eval {

HorizonScores horizon_scores(const metrics::FramePlanMetrics& m, double period) {
  HorizonScores s;
  for (int h = 1; h <= 6; ++h) {
    const int steps = static_cast<int>(std::lround(h / period));
    const bool covered = steps >= 1 && static_cast<int>(m.l2.size()) >= steps;
    const auto i = static_cast<std::size_t>(h - 1);
    s.l2[i] = covered ? metrics::l2_up_to(m, steps) : std::nan("");
    s.collision[i] = covered ? metrics::collision_up_to(m, steps) : std::nan("");
    s.collision_moving[i] =
        covered ? metrics::share_up_to(m.collision_moving, steps) : std::nan("");
    s.collision_static[i] =
        covered ? metrics::share_up_to(m.collision_static, steps) : std::nan("");
  }
  return s;
}

void note_partner(FrameResult& r, const Scene& scene, std::size_t frame,
                  const std::vector<Point2>& plan) {
  for (const metrics::PlanCollision& c : metrics::explain_collisions(scene, frame, plan)) {
    if (!c.counted) continue;
    r.partner_id = c.agent_id;
    r.partner_class = c.agent_class;
    r.partner_step = c.step;
    return;
  }
}

void note_partner_role(FrameResult& r, const Frame& f, const model::Trace& trace,
                       const model::InferenceSettings& settings) {
  const AgentState* agent = nullptr;
  int row = -1;
  for (std::size_t i = 0; i < f.agents.size() && !agent; ++i) {
    if (f.agents[i].id == r.partner_id) {
      agent = &f.agents[i];
      row = static_cast<int>(i);
    }
  }
  // Not in the frame: an agent that enters later (the metric counts those too).
  r.partner_role = debug::selection_role(trace.selection, agent, row, settings);
}

}  // namespace gw::eval
