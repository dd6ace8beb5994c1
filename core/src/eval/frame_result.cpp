#include "gw/eval/frame_result.hpp"

#include <cmath>
#include <cstdio>

#include "gw/eval/report.hpp"
#include "gw/metrics/collision_explanation.hpp"

namespace gw::eval {

namespace {

std::string number(double v, const char* format = "%.4f") {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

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

std::string per_frame_csv(const std::vector<FrameResult>& rows, double period) {
  std::string out = "scene,frame,timestamp,method,settings";
  for (int h = 1; h <= 6; ++h) out += ",l2_" + std::to_string(h) + "s";
  for (int h = 1; h <= 6; ++h) out += ",col_" + std::to_string(h) + "s";
  out += ",partner_id,partner_class,partner_step,chosen_mode,confidence,replan_ms\n";
  for (const FrameResult& r : rows) {
    out += csv_field(r.scene) + "," + std::to_string(r.frame) + "," + number(r.timestamp, "%.3f") +
           "," + csv_field(r.method) + "," + csv_field(r.settings);
    for (int pass = 0; pass < 2; ++pass) {
      for (int h = 1; h <= 6; ++h) {
        const int steps = static_cast<int>(std::lround(h / period));
        std::string v;
        if (r.metrics && static_cast<int>(r.metrics->l2.size()) >= steps) {
          v = pass == 0 ? number(metrics::l2_up_to(*r.metrics, steps))
                        : number(metrics::collision_up_to(*r.metrics, steps));
        }
        out += "," + v;
      }
    }
    out += "," + (r.partner_id >= 0 ? std::to_string(r.partner_id) : std::string()) + "," +
           (r.partner_id >= 0 ? std::string(to_string(r.partner_class)) : std::string()) + "," +
           (r.partner_step >= 0 ? std::to_string(r.partner_step) : std::string()) + "," +
           (r.chosen_mode >= 0 ? std::to_string(r.chosen_mode) : std::string()) + "," +
           number(r.confidence) + "," + number(r.replan_ms, "%.3f") + "\n";
  }
  return out;
}

}  // namespace gw::eval
