#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// The world state W over flow time: ||W(t) - W_cur|| per node with the solver steps and the
// slider's t marked, and the nodes' paths W_cur -> ... -> W_1 projected on their two principal
// components, with W_tgt for reference. Dragging in the left plot scrubs flow time.
void draw_world_state_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
