#pragma once

#include <map>
#include <string>
#include <vector>

#include "panel_registry.hpp"

namespace gw::viewer {

struct PanelRect {
  float x = 0, y = 0, w = 0, h = 0;
};

// Where each shown panel goes, by id, for a display size. The tiles (panel_registry.hpp) have
// fixed places: the scene view top left, two columns on the right, the timeline across, four
// columns along the bottom; the panels of one tile share its height by weight. A tile keeps its
// place when a panel elsewhere is added or hidden, so a picture of a fixed set of panels does
// not move when the registry grows. The scene view alone fills the display. `top` is taken off
// the display's height above the tiles (the menu bar's).
std::map<std::string, PanelRect> compute_layout(float width, float height, float top,
                                                const std::vector<const PanelSpec*>& shown);

}  // namespace gw::viewer
