#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// ECIG cross-attention as a heatmap of ego queries x neighbour slots (one head or the mean), the
// c_int attention of the world state over queries and neighbours below it.
void draw_attention_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
