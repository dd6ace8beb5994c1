#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// L2 and collision per horizon for this frame (current and default parameters), and the chosen
// horizon's L2 across every frame with the current frame marked; click the curve to jump.
void draw_metrics_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
