#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// The selected agent over every frame of the scene: its distance to the ego, the attention it
// received, alpha per mode and whether it was a neighbour, trimmed by K or outside tau, from the
// per-frame series of the shown plan source. Without a selection, the ego's speed and the plan's
// L2 per frame. Clicking a plot goes to that frame.
void draw_agent_timeline_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
