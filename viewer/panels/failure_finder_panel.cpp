#include "panels/failure_finder_panel.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "panels/panel_common.hpp"

namespace gw::viewer {

namespace {

enum Criterion { kCollision, kL2, kEntropy, kAlphaCollapse, kStaticAttention, kUnseenCollision };

// Larger is worse; -1: the frame has nothing to rank by this criterion.
double score(const debug::FrameStats& st, int criterion, int steps) {
  switch (criterion) {
    case kCollision:
      return st.plan ? metrics::collision_up_to(*st.plan, steps) : -1;
    case kL2:
      return st.plan ? metrics::l2_up_to(*st.plan, steps) : -1;
    case kEntropy:
      return st.attention_entropy;
    case kAlphaCollapse:
      return st.alpha_collapse;
    case kStaticAttention:
      return st.static_attention_agent >= 0 ? st.static_attention : -1;
    default:  // the nearer the unseen partner, the worse
      return st.unseen_collision_m >= 0 ? 1.0 / (1.0 + st.unseen_collision_m) : -1;
  }
}

// The score as the user reads it: the attention on the static agent and who it is, or the unseen
// partner's distance; plain numbers for the rest.
std::string score_text(const debug::FrameStats& st, int criterion, double sc) {
  char buf[64];
  if (criterion == kStaticAttention) {
    std::snprintf(buf, sizeof buf, "%.2f #%lld", sc,
                  static_cast<long long>(st.static_attention_agent));
  } else if (criterion == kUnseenCollision) {
    std::snprintf(buf, sizeof buf, "#%lld %.1f m",
                  static_cast<long long>(st.unseen_collision_agent), st.unseen_collision_m);
  } else {
    std::snprintf(buf, sizeof buf, "%.3f", sc);
  }
  return buf;
}

}  // namespace

void draw_failure_finder_panel(debug::Session& s, ViewState& v) {
  ImGui::SetNextItemWidth(-1);
  ImGui::Combo("##criterion", &v.failure_metric,
               "collision (fraction of steps)\0L2 (longest horizon)\0attention entropy\0alpha "
               "collapse\0attention on a static object\0collision with an agent outside K\0");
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
  const bool only_scored = v.failure_metric >= kStaticAttention;  // most frames have none
  for (std::size_t f = 0; f < stats.size(); ++f) {
    if (done[f] && (!only_scored || score(stats[f], v.failure_metric, steps) >= 0))
      order.push_back(static_cast<int>(f));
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
        ImGui::TextUnformatted(score_text(st, v.failure_metric, sc).c_str());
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
