#include "theme.hpp"

#include <imgui.h>

namespace gw::viewer {

void apply_theme() {
  ImGui::StyleColorsDark();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 0;
  st.FrameRounding = 2;
  st.GrabRounding = 2;
  st.WindowBorderSize = 1;
  st.WindowPadding = ImVec2(6, 5);
  st.FramePadding = ImVec2(5, 2);
  st.ItemSpacing = ImVec2(6, 3);
  st.CellPadding = ImVec2(3, 1);
  ImVec4* c = st.Colors;
  // Panels tile the window, so their background is the frame's clear colour (see UiContext) and
  // ImGui draws none: on a software rasteriser a million shaded, blended pixels fewer per frame.
  c[ImGuiCol_WindowBg] = ImVec4(0.11f, 0.12f, 0.135f, 0);
  c[ImGuiCol_TitleBg] = ImVec4(0.15f, 0.16f, 0.18f, 1);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.18f, 0.22f, 0.28f, 1);
  c[ImGuiCol_Header] = ImVec4(0.22f, 0.3f, 0.4f, 1);
  c[ImGuiCol_FrameBg] = ImVec4(0.18f, 0.19f, 0.22f, 1);
}

ImVec4 panel_background() {
  ImVec4 c = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  c.w = 1;
  return c;
}

}  // namespace gw::viewer
