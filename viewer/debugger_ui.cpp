#include "debugger_ui.hpp"

#include <imgui.h>

#include "file_actions.hpp"
#include "layout.hpp"
#include "panels/attention_panel.hpp"
#include "panels/compare_panel.hpp"
#include "panels/failure_finder_panel.hpp"
#include "panels/importance_panel.hpp"
#include "panels/inspector_panel.hpp"
#include "panels/metrics_panel.hpp"
#include "panels/parameters_panel.hpp"
#include "panels/timeline_panel.hpp"
#include "panels/world_state_panel.hpp"

namespace gw::viewer {

namespace {

bool place(const PanelRect& r) {
  if (!r.visible) return false;
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
  return true;
}

}  // namespace

DebuggerUi::DebuggerUi(const std::string& assets_dir) {
  meshes_.load(assets_dir + "/meshes");
  scene_view_.set_meshes(&meshes_);
}

void DebuggerUi::draw(debug::Session& s, ViewState& v, float width, float height, double dt) {
  if (!reported_meshes_ && !meshes_.problems().empty()) {
    v.status = "agents drawn as boxes: " + meshes_.problems();
  }
  reported_meshes_ = true;
  for (const std::string& path : v.dropped_files) open_any_file(s, v, path);
  v.dropped_files.clear();
  s.update();
  const float menu_h = v.panels == PanelSet::All ? menu_bar_.draw(s, v) : 0.0f;
  const Layout l = compute_layout(width, height, menu_h, v.panels);
  if (place(l.timeline)) draw_timeline_panel(s, v, dt);
  s.update();  // a frame change from the timeline shows in this very frame
  if (place(l.scene)) scene_view_.draw(s, v);
  if (place(l.parameters)) draw_parameters_panel(s, v);
  if (place(l.inspector)) draw_inspector_panel(s, v);
  if (place(l.attention)) draw_attention_panel(s, v);
  if (place(l.importance)) draw_importance_panel(s, v);
  if (place(l.world_state)) draw_world_state_panel(s, v);
  if (place(l.metrics)) draw_metrics_panel(s, v);
  if (place(l.compare)) draw_compare_panel(s, v);
  if (place(l.failures)) draw_failure_finder_panel(s, v);
  if (place(l.bookmarks)) bookmarks_.draw(s, v);
}

}  // namespace gw::viewer
