#pragma once

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// ECIG (tau, K, neighbour strategy, graph) and WSCP (steps, solver, flow time) parameters, and the
// agents excluded for counterfactual replans. Every change replans the current frame.
void draw_parameters_panel(debug::Session& s, const ViewState& v, HostLink& h);

}  // namespace gw::viewer
