#pragma once

#include "view_state.hpp"

namespace gw::viewer {

struct PanelRect {
  float x = 0, y = 0, w = 0, h = 0;
  bool visible = false;
};

// Tiled positions of every panel for a display size: the scene view top left, parameters,
// inspector, attention and alpha on the right, the timeline across, and the world state,
// metrics, compare and failure finder along the bottom.
struct Layout {
  PanelRect scene, parameters, inspector, attention, importance, timeline, world_state, metrics,
      compare, failures, bookmarks;
};

// `top` is taken off the display's height above the tiles (the menu bar's).
Layout compute_layout(float width, float height, float top, PanelSet panels);

}  // namespace gw::viewer
