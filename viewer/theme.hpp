#pragma once

#include <imgui.h>

namespace gw::viewer {

// Dark, square, compact ImGui style for dense debugging panels.
void apply_theme();
// The panels' background colour (opaque): the UI clears the frame with it.
ImVec4 panel_background();
// How much larger than the 13 px default the UI is drawn (UiContext's scale): the fixed pixel
// sizes of the layout, plots and overlays are multiplied by it.
inline float ui_scale() {
  return ImGui::GetFontSize() / 13.0f;
}

}  // namespace gw::viewer
