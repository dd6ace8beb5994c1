#pragma once

#include <optional>

#include "layout.hpp"
#include "panel_registry.hpp"

namespace gw::viewer {

// Draws one panel in its window: Begin, the "no scene" / "no model" line when the panel needs
// what is missing, its content, End. Returns the window's rectangle as ImGui left it while the
// mouse is down (a dragged edge resizes it: see moved_splits), else nothing.
std::optional<PanelRect> draw_panel_window(const PanelSpec& panel, PanelContext& c);

}  // namespace gw::viewer
