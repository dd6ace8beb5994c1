#pragma once

#include <imgui.h>

namespace gw::viewer {

// Dark, square, compact ImGui style for dense debugging panels.
void apply_theme();
// The panels' background colour (opaque): the UI clears the frame with it.
ImVec4 panel_background();

}  // namespace gw::viewer
