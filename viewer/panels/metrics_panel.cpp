#include "panels/metrics_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "panels/panel_common.hpp"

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
  ImGui::SetNextItemWidth(90);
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
    ImGui::TextDisabled("L2@%ds per frame (red: collision); max %.2f m", horizon, top);
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 a = ImGui::GetCursorScreenPos();
  const ImVec2 size(avail.x, std::max(avail.y, 40.0f));
  const ImVec2 b(a.x + size.x, a.y + size.y);
  ImGui::InvisibleButton("curve", size);
  const int n = static_cast<int>(values.size());
  auto px = [&](int f, float val) {
    const float x = n > 1 ? float(f) / float(n - 1) : 0.5f;
    return ImVec2(a.x + 6 + x * (size.x - 12), b.y - 4 - val / top * (size.y - 10));
  };
  if (ImGui::IsItemClicked() && n > 1) {
    const float x = (ImGui::GetIO().MousePos.x - a.x - 6) / (size.x - 12);
    s.set_frame(static_cast<std::size_t>(std::clamp(std::lround(x * (n - 1)), 0L, long(n - 1))));
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a, b, IM_COL32(24, 26, 30, 255));
  dl->AddRect(a, b, IM_COL32(70, 72, 78, 255));
  for (int f = 0; f + 1 < n; ++f) {
    if (std::isnan(values[static_cast<std::size_t>(f)]) ||
        std::isnan(values[static_cast<std::size_t>(f + 1)]))
      continue;
    dl->AddLine(px(f, values[static_cast<std::size_t>(f)]),
                px(f + 1, values[static_cast<std::size_t>(f + 1)]), IM_COL32(120, 190, 255, 255),
                1.5f);
  }
  for (int f = 0; f < n; ++f) {
    if (collided[static_cast<std::size_t>(f)]) {
      dl->AddCircleFilled(px(f, values[static_cast<std::size_t>(f)]), 3,
                          to_imu32(palette::kExcluded));
    }
  }
  const ImVec2 m = px(static_cast<int>(s.frame()), 0);
  dl->AddLine(ImVec2(m.x, a.y), ImVec2(m.x, b.y), IM_COL32(255, 240, 80, 255), 2);
}

}  // namespace

void draw_metrics_panel(debug::Session& s, ViewState& v) {
  const Scene& scene = s.scene();
  if (ImGui::BeginTable("l2", kHorizons + 1,
                        ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableSetupColumn("L2 (m)");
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
