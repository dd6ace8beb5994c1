#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// The ego's speed and acceleration over the plan's horizon: the chosen plan, the other modes and
// the recorded ground truth, for the current plan source (model replan or recording).
void draw_kinematics_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
