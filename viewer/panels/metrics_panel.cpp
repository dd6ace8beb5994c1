#include "panels/metrics_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "panels/panel_common.hpp"
#include "plot.hpp"
#include "theme.hpp"

namespace gw::viewer {

namespace {

constexpr int kHorizons = 6;

// Whole-second horizons the plan covers (a model with a short T has fewer).
int available_horizons(const debug::Session& s) {
  const double seconds = s.horizon_steps() * s.scene().period;
  return std::clamp(static_cast<int>(seconds + 1e-9), 1, kHorizons);
}

int steps_for(const Scene& scene, int seconds) {
  return static_cast<int>(std::lround(seconds / scene.period));
}

void metric_row(const char* name, const Scene& scene,
                const std::optional<metrics::FramePlanMetrics>& m) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(name);
  for (int h = 1; h <= kHorizons; ++h) {
    ImGui::TableSetColumnIndex(h);
    if (!m || static_cast<int>(m->l2.size()) < steps_for(scene, h)) {
      ImGui::TextDisabled("-");
      continue;
    }
    const int k = steps_for(scene, h);
    const double col = metrics::collision_up_to(*m, k);
    if (col > 0) {
      ImGui::TextColored(to_imvec4(palette::kExcluded), "%.2f*", metrics::l2_up_to(*m, k));
    } else {
      ImGui::Text("%.2f", metrics::l2_up_to(*m, k));
    }
  }
}

void curve(debug::Session& s, ViewState& v) {
  const auto& series = s.series();
  const std::vector<debug::FrameStats> stats = series.results();
  const std::vector<char> done = series.done_mask();
  v.metrics_horizon = std::min(v.metrics_horizon, available_horizons(s) - 1);
  const int horizon = v.metrics_horizon + 1;
  const int k = steps_for(s.scene(), horizon);
  std::vector<float> values(stats.size(), std::nanf(""));
  std::vector<char> collided(stats.size(), 0);
  float top = 1e-3f;
  for (std::size_t f = 0; f < stats.size(); ++f) {
    if (!done[f] || !stats[f].plan || static_cast<int>(stats[f].plan->l2.size()) < k) continue;
    values[f] = static_cast<float>(metrics::l2_up_to(*stats[f].plan, k));
    collided[f] = metrics::collision_up_to(*stats[f].plan, k) > 0;
    top = std::max(top, values[f]);
  }
  ImGui::SetNextItemWidth(90 * ui_scale());
  ImGui::Combo("horizon", &v.metrics_horizon,
               "1 s\0"
               "2 s\0"
               "3 s\0"
               "4 s\0"
               "5 s\0"
               "6 s\0",
               available_horizons(s));
  ImGui::SameLine();
  if (series.running()) {
    ImGui::ProgressBar(series.progress(), ImVec2(-1, 0), "replanning every frame");
  } else if (series.stopped_by_budget()) {
    ImGui::TextColored(to_imvec4(palette::kExcluded),
                       "L2@%ds: first %d of %d frames (series stopped at its %.0f s budget)",
                       horizon, series.frames_done(), series.frame_total(), series.time_budget());
  } else {
    ImGui::TextDisabled("L2@%ds per frame (magenta: collision); max %.2f m", horizon, top);
  }
  const Scene& scene = s.scene();
  PlotSeries l2{numbered("L2@", horizon) + "s", {}, {}, Rgba{0.47f, 0.75f, 1.0f, 1}, 1.5f};
  PlotSeries hits{"collision", {}, {}, palette::kCollision, 1.5f};
  hits.markers_only = true;
  for (std::size_t f = 0; f < values.size(); ++f) {
    const double t = scene.frames[f].timestamp - scene.frames.front().timestamp;
    l2.x.push_back(t);
    l2.y.push_back(values[f]);
    hits.x.push_back(t);
    hits.y.push_back(collided[f] ? values[f] : std::nan(""));
  }
  PlotAxes axes{"scene time (s)", numbered("L2@", horizon) + "s (m)"};
  axes.cursor_x = scene.frames[s.frame()].timestamp - scene.frames.front().timestamp;
  axes.x_min = 0;
  axes.x_max = std::max(scene.frames.back().timestamp - scene.frames.front().timestamp, 1e-3);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const auto clicked =
      draw_plot("curve", ImVec2(avail.x, std::max(avail.y, 60.0f)), axes, {l2, hits});
  if (clicked) {
    std::size_t best = 0;
    for (std::size_t f = 0; f < l2.x.size(); ++f) {
      if (std::fabs(l2.x[f] - *clicked) < std::fabs(l2.x[best] - *clicked)) best = f;
    }
    s.set_frame(best);
  }
}

}  // namespace

void draw_metrics_panel(debug::Session& s, ViewState& v) {
  const Scene& scene = s.scene();
  if (ImGui::BeginTable("l2", kHorizons + 1,
                        ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableSetupColumn("L2 (m)", ImGuiTableColumnFlags_WidthFixed,
                            ImGui::CalcTextSize("current").x);
    for (int h = 1; h <= kHorizons; ++h)
      ImGui::TableSetupColumn((std::to_string(h) + " s").c_str());
    ImGui::TableHeadersRow();
    metric_row("current", scene, s.plan_metrics());
    metric_row("default", scene, s.default_plan_metrics());
    ImGui::EndTable();
  }
  if (!s.plan_metrics()) {
    ImGui::TextDisabled("ground-truth future incomplete at this frame: not scored");
  } else {
    int collisions = 0;
    for (char c : s.plan_metrics()->collision) collisions += c;
    ImGui::TextDisabled("* = planned ego box overlaps an agent; %d of %zu steps", collisions,
                        s.plan_metrics()->collision.size());
  }
  curve(s, v);
}

}  // namespace gw::viewer
