#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Every frame of the scene ranked by a failure criterion (collision, L2@6s, attention entropy,
// alpha collapse) under the current parameters; click a row to jump there.
void draw_failure_finder_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
