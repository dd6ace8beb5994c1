#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// The plan with the model's default parameters against the current one: numbers and a small
// overlay in ego coordinates (the scene view can overlay it too).
void draw_compare_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
