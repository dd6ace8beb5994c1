#pragma once

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Frame slider, play/pause, step and speed; keys: space plays, left/right step, Home/End jump.
// `dt` is the wall time since the last UI frame (0 in snapshots).
void draw_timeline_panel(debug::Session& s, ViewState& v, const HostLink& h, double dt);

}  // namespace gw::viewer
