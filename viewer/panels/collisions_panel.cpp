#include "panels/collisions_panel.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "panels/panel_common.hpp"
#include "render/scene_renderer.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

void draw_collisions_panel(debug::Session& s, ViewState& v) {
  const auto& all = s.plan_collisions();
  if (v.collision_row >= static_cast<int>(all.size())) v.collision_row = -1;
  const metrics::PlanCollision* shown = shown_collision(s, v);
  if (!s.has_plan()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("%s", no_plan_message(s).c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  const std::size_t steps = static_cast<std::size_t>(s.horizon_steps());
  if (s.current_frame().ego.future.size() < std::max<std::size_t>(steps, 1)) {
    ImGui::TextDisabled("ground-truth future incomplete at this frame: nothing to collide with");
    return;
  }
  const std::string& first = s.plan_explanation();
  if (s.plan_source() != debug::PlanSource::Model)
    ImGui::TextDisabled("plan source: %s", std::string(debug::to_string(s.plan_source())).c_str());
  if (first.empty()) {
    ImGui::TextColored(to_imvec4(palette::kEgo), "no collision within %.1f s",
                       static_cast<double>(steps) * s.scene().period);
  } else {
    // In a short panel the explanation keeps to two lines (all of it on hover), so the table of
    // overlaps stays in view.
    const float line = ImGui::GetTextLineHeightWithSpacing();
    const float wrap = ImGui::GetContentRegionAvail().x;
    const float needed = ImGui::CalcTextSize(first.c_str(), nullptr, false, wrap).y;
    const bool short_panel = ImGui::GetContentRegionAvail().y < 7 * line && needed > 2 * line;
    ImGui::PushStyleColor(ImGuiCol_Text, to_imvec4(palette::kCollision));
    if (short_panel) {
      ImGui::BeginChild("explanation", ImVec2(0, 2 * line), false, ImGuiWindowFlags_NoScrollbar);
      ImGui::TextWrapped("%s", first.c_str());
      ImGui::EndChild();
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", first.c_str());
    } else {
      ImGui::TextWrapped("%s", first.c_str());
    }
    ImGui::PopStyleColor();
  }
  if (all.empty()) return;
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("collisions", 4, flags)) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("t (s)");
  ImGui::TableSetupColumn("agent");
  ImGui::TableSetupColumn("depth (m)");
  ImGui::TableSetupColumn("metric");
  ImGui::TableHeadersRow();
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(all.size()));
  while (clipper.Step()) {
    for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r) {
      const metrics::PlanCollision& c = all[static_cast<std::size_t>(r)];
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      char t[32];
      std::snprintf(t, sizeof t, "%.1f##row%d", c.time_s, r);
      if (ImGui::Selectable(t, shown == &c, ImGuiSelectableFlags_SpanAllColumns)) {
        v.collision_row = r;
        v.selected_agent = c.agent_id;
      }
      probe::item("collisions/row/" + std::to_string(r));
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%s %s", std::string(to_string(c.agent_class)).c_str(),
                  agent_label(c.agent_id).c_str());
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%.2f", c.depth_m);
      ImGui::TableSetColumnIndex(3);
      if (c.counted) {
        ImGui::TextUnformatted("counted");
      } else {
        ImGui::TextDisabled("not: recording collides too");
      }
    }
  }
  ImGui::EndTable();
}

}  // namespace gw::viewer
