#pragma once

namespace gw::viewer {

// Dark, square, compact ImGui style for dense debugging panels.
void apply_theme();

}  // namespace gw::viewer
