#pragma once

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// The inspected agent: state, whether ECIG selected it and why, the attention it receives, its
// alpha and predicted modes; exclude it and replan (counterfactual).
void draw_inspector_panel(debug::Session& s, ViewState& v, HostLink& h);

// Why the agent is or is not one of the K neighbours, in one sentence.
std::string selection_reason(const debug::Session& s, std::int64_t id);

}  // namespace gw::viewer
