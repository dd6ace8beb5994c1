#pragma once

#include <nlohmann/json.hpp>

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// What the window is showing and doing, for scripted tests of the real window (gwdebug
// --state-file): the frame, the settings, whether the shown plan, the planner and the per-frame
// series are done, the status line, and where the named widgets are (ui_probe.hpp). Tests wait
// for these states instead of sleeping.
nlohmann::json state_report(debug::Session& s, const ViewState& v, const HostLink& h,
                            long frames_drawn);

}  // namespace gw::viewer
