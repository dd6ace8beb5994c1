#include "panels/results_failures.hpp"

#include <imgui.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "panels/panel_common.hpp"
#include "theme.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

void draw_scene_folder_popup(EvalResults& r) {
  if (!ImGui::BeginPopup("scene_folder")) return;
  char folder[1024];
  std::snprintf(folder, sizeof folder, "%s", r.scene_folder.c_str());
  ImGui::TextUnformatted("Folder of the scene files (NAME.gwscene.json); else they are looked");
  ImGui::TextUnformatted("for beside the results file and the open scene:");
  ImGui::SetNextItemWidth(420 * ui_scale());
  if (ImGui::InputText("##scenes", folder, sizeof folder)) r.scene_folder = folder;
  ImGui::EndPopup();
}

void draw_results_failures(const debug::Session& s, EvalResults& r, const std::string& scene_path) {
  const auto& methods = r.methods();
  if (methods.empty()) {
    ImGui::TextDisabled("no results");
    return;
  }
  const float avail = ImGui::GetContentRegionAvail().x;
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  ImGui::SetNextItemWidth(avail * 0.45f - gap);
  if (ImGui::BeginCombo("##row", methods[static_cast<std::size_t>(r.method)].c_str())) {
    for (std::size_t i = 0; i < methods.size(); ++i) {
      if (ImGui::Selectable(methods[i].c_str(), static_cast<int>(i) == r.method))
        r.method = static_cast<int>(i);
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the evaluation's row (method or grid point)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(avail * 0.3f - gap);
  // Collision, L2, then NAVSIM's scores where the run had --score navsim.
  if (ImGui::BeginCombo("##by", std::string(eval::criterion_name(r.criterion)).c_str())) {
    for (int c = 0; c < eval::kResultCriteria; ++c) {
      if (ImGui::Selectable(std::string(eval::criterion_name(c)).c_str(), c == r.criterion))
        r.criterion = c;
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "rank by: collision, L2, or a driving score (lowest first; eval --score navsim)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::SliderInt("##horizon", &r.horizon_s, 1, 6, "%d s");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the horizon: scores up to this many seconds");

  const auto& ranked = r.ranked();
  const auto& results = r.results();
  const bool collision = r.criterion == static_cast<int>(eval::ResultCriterion::Collision);
  const bool driving = eval::is_driving_criterion(r.criterion);
  std::size_t scored = 0;
  for (const eval::FrameResult& f : results)
    scored += (driving ? f.driving.has_value() : f.scores.has_value()) &&
              f.method == methods[static_cast<std::size_t>(r.method)];
  char first_column[96];
  std::snprintf(first_column, sizeof first_column, "scene (%zu of %zu frames %s)", ranked.size(),
                scored,
                collision ? "collide"
                : driving ? "below 1"
                          : "scored");
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("result_failures", 4, flags)) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn(first_column, 0, 2.6f);
  ImGui::TableSetupColumn("frame", 0, 0.7f);
  const std::string value_column = collision ? "col (%)"
                                   : driving ? std::string(eval::criterion_name(r.criterion))
                                             : "L2 (m)";
  ImGui::TableSetupColumn(value_column.c_str(), 0, 0.8f);
  ImGui::TableSetupColumn("partner", 0, 1.6f);
  ImGui::TableHeadersRow();
  const std::string current = s.has_scene() ? s.scene().name : "";
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(ranked.size()));
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const eval::RankedResult& rank = ranked[static_cast<std::size_t>(i)];
      const eval::FrameResult& f = results[rank.index];
      const bool found = !r.find_scene(f.scene, scene_path).empty();
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::PushID(i);
      if (!found)
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      const bool here = f.scene == current && f.frame == s.frame();
      if (ImGui::Selectable(f.scene.c_str(), here, ImGuiSelectableFlags_SpanAllColumns))
        r.pending_jump = rank.index;
      probe::item("results/row/" + std::to_string(i));
      if (ImGui::IsItemHovered()) {
        if (found) {
          ImGui::SetTooltip("%s frame %zu (t = %.1f s), %s", f.scene.c_str(), f.frame, f.timestamp,
                            f.settings.empty() ? "no settings" : f.settings.c_str());
        } else {
          ImGui::SetTooltip("%s.gwscene.json not found: set the scene folder above",
                            f.scene.c_str());
        }
      }
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%zu", f.frame);
      ImGui::TableSetColumnIndex(2);
      if (collision) {
        ImGui::Text("%.0f", 100 * rank.score);
      } else if (driving) {
        ImGui::Text("%.3f", rank.score);
        if (ImGui::IsItemHovered() && f.driving && !f.driving->reason.empty())
          ImGui::SetTooltip("%s", f.driving->reason.c_str());
      } else {
        ImGui::Text("%.2f", rank.score);
      }
      ImGui::TableSetColumnIndex(3);
      if (f.partner_id >= 0) {
        ImGui::Text("%s #%lld", std::string(to_string(f.partner_class)).c_str(),
                    static_cast<long long>(f.partner_id));
      } else {
        ImGui::TextDisabled("-");
      }
      if (!found) ImGui::PopStyleColor();
      ImGui::PopID();
    }
  }
  ImGui::EndTable();
}

}  // namespace gw::viewer
