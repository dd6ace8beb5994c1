#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Every overlap of the chosen plan's ego box with another agent at the same future step: when,
// with whom, how deep, and whether the metric counts it. A click selects the partner and draws
// that step's two boxes in the scene.
void draw_collisions_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
