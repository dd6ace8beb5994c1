#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// alpha = sigmoid(f_imp) for every agent and mode at the current flow time, as a sortable table;
// clicking a row inspects the agent.
void draw_importance_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
