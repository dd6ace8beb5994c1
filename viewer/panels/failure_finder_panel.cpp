#include "panels/failure_finder_panel.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "panels/panel_common.hpp"

namespace gw::viewer {

namespace {

double score(const debug::FrameStats& st, int criterion, int steps) {
  switch (criterion) {
    case 0:
      return st.plan ? metrics::collision_up_to(*st.plan, steps) : -1;
    case 1:
      return st.plan ? metrics::l2_up_to(*st.plan, steps) : -1;
    case 2:
      return st.attention_entropy;
    default:
      return st.alpha_collapse;
  }
}

}  // namespace

void draw_failure_finder_panel(debug::Session& s, ViewState& v) {
  ImGui::SetNextItemWidth(-1);
  ImGui::Combo("##criterion", &v.failure_metric,
               "collision (fraction of steps)\0L2 (longest horizon)\0attention entropy\0alpha "
               "collapse\0");
  const auto& series = s.series();
  if (const std::string e = series.error(); !e.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, to_imvec4(palette::kCollision));
    ImGui::TextWrapped("the per-frame run stopped: %s", e.c_str());
    ImGui::PopStyleColor();
  }
  if (series.running()) ImGui::ProgressBar(series.progress(), ImVec2(-1, 0));
  if (series.stopped_by_budget()) {
    ImGui::TextColored(to_imvec4(palette::kExcluded),
                       "ranks the first %d of %d frames (time budget)", series.frames_done(),
                       series.frame_total());
  }
  const std::vector<debug::FrameStats> stats = series.results();
  const std::vector<char> done = series.done_mask();
  if (s.frame() < stats.size() && done[s.frame()] && !stats[s.frame()].explanation.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, to_imvec4(palette::kCollision));
    ImGui::TextWrapped("frame %zu: %s", s.frame(), stats[s.frame()].explanation.c_str());
    ImGui::PopStyleColor();
  }
  // L2 over the longest whole-second horizon the plan covers, at most 6 s.
  const int seconds =
      std::clamp(static_cast<int>(s.horizon_steps() * s.scene().period + 1e-9), 1, 6);
  const int steps = static_cast<int>(std::lround(seconds / s.scene().period));
  std::vector<int> order;
  for (std::size_t f = 0; f < stats.size(); ++f) {
    if (done[f]) order.push_back(static_cast<int>(f));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return score(stats[static_cast<std::size_t>(a)], v.failure_metric, steps) >
           score(stats[static_cast<std::size_t>(b)], v.failure_metric, steps);
  });
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("failures", 4, flags)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("frame");
    ImGui::TableSetupColumn("score");
    ImGui::TableSetupColumn(numbered("L2@", seconds).append("s").c_str());
    ImGui::TableSetupColumn("nbrs");
    ImGui::TableHeadersRow();
    for (int f : order) {
      const auto& st = stats[static_cast<std::size_t>(f)];
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      char label[32];
      std::snprintf(label, sizeof label, "%d", f);
      if (ImGui::Selectable(label, static_cast<std::size_t>(f) == s.frame(),
                            ImGuiSelectableFlags_SpanAllColumns)) {
        s.set_frame(static_cast<std::size_t>(f));
      }
      if (!st.explanation.empty() && ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s", st.explanation.c_str());
      }
      ImGui::TableSetColumnIndex(1);
      const double sc = score(st, v.failure_metric, steps);
      if (sc < 0) {
        ImGui::TextDisabled("n/a");
      } else {
        ImGui::Text("%.3f", sc);
      }
      ImGui::TableSetColumnIndex(2);
      if (st.plan) {
        ImGui::Text("%.2f", metrics::l2_up_to(*st.plan, steps));
      } else {
        ImGui::TextDisabled("-");
      }
      ImGui::TableSetColumnIndex(3);
      ImGui::Text("%d", st.selected);
    }
    ImGui::EndTable();
  }
}

}  // namespace gw::viewer
