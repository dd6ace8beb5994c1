#pragma once

#include "panel_registry.hpp"

namespace gw::viewer {

// Draws one panel in its window: Begin, the "no scene" / "no model" line when the panel needs
// what is missing, its content, End.
void draw_panel_window(const PanelSpec& panel, PanelContext& c);

}  // namespace gw::viewer
