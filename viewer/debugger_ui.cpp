#include "debugger_ui.hpp"

#include <imgui.h>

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

void DebuggerUi::draw(debug::Session& s, ViewState& v, float width, float height, double dt) {
  s.update();
  const Layout l = compute_layout(width, height, v.panels);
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
}

}  // namespace gw::viewer
