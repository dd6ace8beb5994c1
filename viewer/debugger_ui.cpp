#include "debugger_ui.hpp"

#include <imgui.h>

#include <algorithm>

#include "file_actions.hpp"
#include "gw/debug/failure_ranking.hpp"
#include "layout.hpp"
#include "panel_window.hpp"
#include "panels/help_overlay.hpp"
#include "panels/panel_common.hpp"
#include "theme.hpp"

namespace gw::viewer {

DebuggerUi::DebuggerUi(const std::string& assets_dir) {
  meshes_.load(assets_dir + "/meshes");
  panels_ = make_panels(&meshes_);
}

std::string DebuggerUi::unknown_panel(const std::vector<std::string>& ids) const {
  for (const std::string& id : ids) {
    if (std::none_of(panels_.begin(), panels_.end(), [&](const auto& p) { return p.id == id; })) {
      return id.empty() ? "(empty)" : id;
    }
  }
  return "";
}

std::string DebuggerUi::panel_ids() const {
  std::string out;
  for (const PanelSpec& p : panels_) out += (out.empty() ? "" : ",") + p.id;
  return out;
}

void DebuggerUi::draw(debug::Session& s, ViewState& v, HostLink& host, float width, float height,
                      double dt) {
  if (!reported_meshes_ && !meshes_.problems().empty()) {
    host.status = "agents drawn as boxes: " + meshes_.problems();
  }
  reported_meshes_ = true;
  for (const std::string& path : host.dropped_files) open_any_file(s, v, host, path);
  host.dropped_files.clear();
  apply_result_jump(s, v, host);
  note_ui_frame();

  std::vector<const PanelSpec*> shown;
  for (const PanelSpec& p : panels_) {
    if (v.panel_shown(p.id, p.opt_in)) shown.push_back(&p);
  }
  const bool menu = shown.size() > 1;
  const float menu_h = menu_bar_.draw(s, v, host, panels_, menu);
  const auto places = compute_layout(width, height, menu_h, shown, v.splits, ui_scale());
  PanelContext c{s, v, host, dt};
  LayoutSplits moved = v.splits;
  const bool tracks = tracks_shown(shown);
  const auto draw = [&](const PanelSpec* p) {
    const PanelPlace& place = places.at(p->id);
    const PanelRect& r = place.rect;
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
    // Dragging a panel's edge moves the border between tiles: every panel follows next frame.
    if (const auto now = draw_panel_window(*p, c)) {
      const LayoutSplits m =
          moved_splits(v.splits, place, *now, width, height, menu_h, tracks, ui_scale());
      if (!(m == v.splits)) moved = m;
    }
  };
  for (const PanelSpec* p : shown) {
    if (p->before_update) draw(p);
  }
  // Ranking frames by PDMS needs the per-frame series to score them (about 4 ms a frame).
  const auto ranked_by = static_cast<debug::FailureCriterion>(v.failure_metric);
  s.set_series_driving_score(ranked_by == debug::FailureCriterion::Pdms ||
                             ranked_by == debug::FailureCriterion::Epdms);
  s.update();  // once per frame, after the panels that change the frame
  if (!s.plan_problem().empty() && s.plan_problem() != reported_problem_) {
    host.status = "error: " + s.plan_problem();
  }
  reported_problem_ = s.plan_problem();
  for (const PanelSpec* p : shown) {
    if (!p->before_update) draw(p);
  }
  if (!(moved == v.splits)) {
    v.splits = moved;
    host.redraw_requested = true;
  }
  if (host.help_key) v.show_help = !v.show_help;
  host.help_key = false;
  draw_help_overlay(v, width, height);
}

}  // namespace gw::viewer
