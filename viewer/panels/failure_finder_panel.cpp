#include "panels/failure_finder_panel.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "gw/debug/failure_ranking.hpp"
#include "panels/panel_common.hpp"
#include "panels/results_failures.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

namespace {

void draw_scene_failures(debug::Session& s, ViewState& v) {
  ImGui::SetNextItemWidth(-1);
  ImGui::Combo("##criterion", &v.failure_metric,
               "collision (fraction of steps)\0L2 (longest horizon)\0attention entropy\0alpha "
               "collapse\0attention on a static object\0collision with an agent outside K\0"
               "PDMS (NAVSIM v1.1, lowest first)\0EPDMS (NAVSIM v2, lowest first)\0");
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
  const int seconds = debug::failure_horizon_seconds(s.horizon_steps(), s.scene().period);
  const int steps = static_cast<int>(std::lround(seconds / s.scene().period));
  const auto criterion = static_cast<debug::FailureCriterion>(v.failure_metric);
  const std::vector<int> order = debug::rank_failures(stats, done, criterion, steps);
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
      probe::item("failures/frame/" + std::string(label));
      const bool driving =
          criterion == debug::FailureCriterion::Pdms || criterion == debug::FailureCriterion::Epdms;
      const std::string& why = driving ? st.score_reason : st.explanation;
      if (!why.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", why.c_str());
      ImGui::TableSetColumnIndex(1);
      const double sc = debug::failure_score(st, criterion, steps);
      if (sc < 0) {
        ImGui::TextDisabled("n/a");
      } else {
        ImGui::TextUnformatted(debug::failure_score_text(st, criterion, sc).c_str());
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

}  // namespace

void draw_failure_finder_panel(debug::Session& s, ViewState& v) {
  if (!v.eval_results) {
    draw_scene_failures(s, v);
    return;
  }
  EvalResults& r = *v.eval_results;
  bool keep = true;
  if (ImGui::BeginTabBar("finder_source")) {
    if (ImGui::BeginTabItem("this scene")) {
      draw_scene_failures(s, v);
      ImGui::EndTabItem();
    }
    const std::string title = std::filesystem::path(r.path()).filename().string() + "###results";
    const ImGuiTabItemFlags select = r.select_tab ? ImGuiTabItemFlags_SetSelected : 0;
    r.select_tab = false;
    if (ImGui::BeginTabItem(title.c_str(), &keep, select)) {
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r.path().c_str());
      draw_results_failures(s, r, v.scene_path);
      ImGui::EndTabItem();
    }
    if (ImGui::TabItemButton("scenes...", ImGuiTabItemFlags_Trailing))
      ImGui::OpenPopup("scene_folder");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("where the results' scenes are opened from: %s", r.scene_folder.c_str());
    draw_scene_folder_popup(r);
    ImGui::EndTabBar();
  }
  if (!keep) v.eval_results.reset();
}

}  // namespace gw::viewer
