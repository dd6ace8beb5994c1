#pragma once

#include <map>
#include <string>
#include <vector>

#include "layout_splits.hpp"
#include "panel_registry.hpp"

namespace gw::viewer {

struct PanelRect {
  float x = 0, y = 0, w = 0, h = 0;
};

// A border a panel edge lies on: dragging that edge moves it.
enum class Border { None, SceneRight, RightFarRight, Top, TracksBottom, Bottom1, Bottom2, Bottom3 };

struct PanelPlace {
  PanelRect rect;
  Border left = Border::None, right = Border::None, top = Border::None, bottom = Border::None;
};

// Where each shown panel goes, by id, for a display size. The tiles (panel_registry.hpp) have
// fixed places: the scene view top left, two columns on the right, the timeline across, the
// per-agent tracks across under it (only when shown: the rows above then give up height), four
// columns along the bottom; the panels of one tile share its height by weight. A tile keeps its
// place when a panel elsewhere is added or hidden, so a picture of a fixed set of panels does
// not move when the registry grows. The scene view alone fills the display. `top` is taken off
// the display's height above the tiles (the menu bar's). Every tile keeps a usable minimum size
// whatever the splits say. `scale` is the UI's (theme.hpp): the timeline's fixed height grows
// with the font.
std::map<std::string, PanelPlace> compute_layout(float width, float height, float top,
                                                 const std::vector<const PanelSpec*>& shown,
                                                 const LayoutSplits& splits = {},
                                                 float scale = 1.0f);

// The splits after the user dragged one edge of a panel placed at `before` to `after` (the
// window's rectangle as ImGui left it); unchanged when no edge on a border moved.
LayoutSplits moved_splits(const LayoutSplits& splits, const PanelPlace& before,
                          const PanelRect& after, float width, float height, float top,
                          bool tracks_shown, float scale = 1.0f);
// Whether the per-agent tracks tile is in use among `shown`.
bool tracks_shown(const std::vector<const PanelSpec*>& shown);

}  // namespace gw::viewer
