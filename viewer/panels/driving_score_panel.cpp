#include "panels/driving_score_panel.hpp"

#include <cstdio>
#include <string>

#include "gw/debug/driving_score_view.hpp"
#include "panels/panel_common.hpp"
#include "render/colour.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

namespace {

using score::SubScore;

ImVec4 score_colour(double v) {
  if (v >= 1.0 - 1e-9) return to_imvec4(palette::kEgo);
  if (v <= 1e-9) return to_imvec4(palette::kScoreFailure);
  return to_imvec4(palette::kCandidate);
}

void value_cell(const std::optional<double>& v, const char* why, bool filtered) {
  if (!v) {
    ImGui::TextDisabled("n/a");
    if (ImGui::IsItemHovered() && why && *why) ImGui::SetTooltip("%s", why);
    return;
  }
  ImGui::TextColored(score_colour(*v), "%.3f%s", *v, filtered ? "*" : "");
  if (ImGui::IsItemHovered()) {
    if (filtered) {
      ImGui::SetTooltip("the logged human fails it too: NAVSIM v2 counts it as passed (%s)", why);
    } else if (why && *why) {
      ImGui::SetTooltip("%s", why);
    }
  }
}

// Short enough for a narrow panel; the long name is the row's tooltip.
const char* short_name(SubScore s) {
  static constexpr const char* names[] = {
      "NC collision", "DAC area", "DDC direction", "TLC lights",         "EP progress",
      "TTC",          "LK lane",  "C comfort",     "HC history comfort", "EC extended"};
  return names[static_cast<int>(s)];
}

const score::SubScoreValue* sub_of(const score::PlanScore* p, SubScore s) {
  return p ? &(*p)[s] : nullptr;
}

}  // namespace

void draw_driving_score_panel(debug::Session& s, ViewState& v) {
  if (!s.has_scene()) return;
  if (!v.driving_score) v.driving_score = std::make_shared<debug::DrivingScoreView>();
  debug::DrivingScoreView& d = *v.driving_score;
  d.update(s);
  ImGui::PushTextWrapPos(0);
  if (!d.unavailable().empty()) {
    ImGui::TextDisabled("%s", d.unavailable().c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  const score::PlanScore* shown = d.shown();
  if (!shown) ImGui::TextDisabled("%s", no_plan_message(s).c_str());
  if (shown && shown->pdms && shown->epdms) {
    ImGui::Text("shown: PDMS %.3f, EPDMS %.3f", *shown->pdms, *shown->epdms);
  }
  ImGui::PopTextWrapPos();

  const score::PlanScore* plans[] = {shown, d.defaults(), d.pdm_closed()};
  const char* names[] = {"shown", "defaults", "PDM-Closed"};
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_BordersInnerV;
  if (ImGui::BeginTable("driving_score", 4, flags)) {
    ImGui::TableSetupColumn("sub-score", ImGuiTableColumnFlags_WidthStretch, 2.2f);
    for (const char* n : names) ImGui::TableSetupColumn(n, ImGuiTableColumnFlags_WidthStretch, 1);
    ImGui::TableHeadersRow();
    for (int row = 0; row < 2; ++row) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(row == 0 ? "PDMS (v1.1)" : "EPDMS (v2)");
      for (int c = 0; c < 3; ++c) {
        ImGui::TableSetColumnIndex(c + 1);
        const score::PlanScore* p = plans[c];
        if (!p) {
          ImGui::TextDisabled("-");
          continue;
        }
        value_cell(row == 0 ? p->pdms : p->epdms, "", false);
      }
    }
    for (int i = 0; i < score::kSubScores; ++i) {
      const auto sub = static_cast<SubScore>(i);
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(short_name(sub));
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", std::string(score::long_name(sub)).c_str());
      for (int c = 0; c < 3; ++c) {
        ImGui::TableSetColumnIndex(c + 1);
        const score::SubScoreValue* sv = sub_of(plans[c], sub);
        if (!sv) {
          ImGui::TextDisabled("-");
          continue;
        }
        value_cell(sv->value, sv->why.c_str(), sv->human_filtered);
      }
    }
    ImGui::EndTable();
  }
  if (!shown) return;
  // --score-focus: the sub-score's own step.
  if (v.score_focus >= 0 && v.score_focus_step == -2)
    v.score_focus_step = shown->sub[static_cast<std::size_t>(v.score_focus)].step;

  // The shown plan's reasons: one line per sub-score below 1; a click draws it in the scene.
  bool any = false;
  for (int i = 0; i < score::kSubScores; ++i) {
    const score::SubScoreValue& sv = shown->sub[static_cast<std::size_t>(i)];
    const bool below = (sv.raw && *sv.raw < 1.0) || (sv.value && *sv.value < 1.0);
    if (!below || sv.why.empty()) continue;
    if (!any) {
      ImGui::Separator();
      ImGui::TextDisabled("why, for the shown plan (show: draw it in the scene)");
    }
    any = true;
    std::string line = std::string(score::column_name(static_cast<SubScore>(i))) + ": " + sv.why;
    if (sv.human_filtered) line += "; the human fails it too, not counted";
    const bool selected = v.score_focus == i;
    ImGui::PushID(i);
    if (ImGui::SmallButton(selected ? "hide" : "show")) {
      v.score_focus = selected ? -1 : i;
      v.score_focus_step = selected ? -1 : sv.step;
    }
    ImGui::PopID();
    probe::item("driving_score/reason/" +
                std::string(score::column_name(static_cast<SubScore>(i))));
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, score_colour(sv.value.value_or(0)));
    ImGui::PushTextWrapPos(0);
    ImGui::TextUnformatted(line.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
  }
  if (!any) ImGui::TextColored(to_imvec4(palette::kEgo), "every sub-score of the shown plan is 1");
  if (shown->progress_m && shown->pdm_closed_progress_m) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("progress %.1f m along the route, PDM-Closed %.1f m", *shown->progress_m,
                        *shown->pdm_closed_progress_m);
    ImGui::PopTextWrapPos();
  }
  ImGui::Checkbox("drivable area and route", &v.show_road);
  probe::item("driving_score/show_road");
  ImGui::SameLine();
  ImGui::Checkbox("tracked plan", &v.show_tracked);
  probe::item("driving_score/show_tracked");
}

}  // namespace gw::viewer
