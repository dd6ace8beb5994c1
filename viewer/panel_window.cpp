#include "panel_window.hpp"

#include "panels/panel_common.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

namespace {

// The line a panel shows instead of its content when there is nothing to show yet.
bool explain_missing(const debug::Session& s, PanelNeeds needs) {
  if (needs == PanelNeeds::Nothing) return false;
  if (!s.has_scene() || s.frame_count() == 0) {
    ImGui::TextDisabled("No scene open.");
    return true;
  }
  if (needs == PanelNeeds::Model && !s.has_model()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled(
        "No model loaded: File > Open model, drop a .safetensors file here, or pass --model FILE.");
    ImGui::PopTextWrapPos();
    return true;
  }
  if (needs == PanelNeeds::Plan && !s.has_plan()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("%s", no_plan_message(s).c_str());
    ImGui::PopTextWrapPos();
    return true;
  }
  return false;
}

}  // namespace

std::optional<PanelRect> draw_panel_window(const PanelSpec& panel, PanelContext& c) {
  if (panel.padding >= 0) {
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(panel.padding, panel.padding));
  }
  const bool open = ImGui::Begin(panel.title.c_str(), nullptr, panel.window_flags);
  if (panel.padding >= 0) ImGui::PopStyleVar();
  if (open && !explain_missing(c.session, panel.needs)) panel.content(c);
  probe::rect("panel/" + panel.id, ImGui::GetWindowPos(),
              ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowSize().x,
                     ImGui::GetWindowPos().y + ImGui::GetWindowSize().y));
  // A collapsed window is not a resized one; an edge moves only while the mouse drags it.
  std::optional<PanelRect> rect;
  if (!ImGui::IsWindowCollapsed() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rect = PanelRect{pos.x, pos.y, size.x, size.y};
  }
  ImGui::End();
  return rect;
}

}  // namespace gw::viewer
