#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// The shown plan against another (the model's defaults, another plan source) in aligned columns:
// plan, chosen mode, L2, first collision, neighbours, top attention, alpha of the inspected agent;
// and both plans in ego coordinates. "split view" puts the other plan beside it in the scene.
void draw_compare_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
