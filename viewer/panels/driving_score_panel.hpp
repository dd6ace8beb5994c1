#pragma once

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// NAVSIM's PDMS and EPDMS of the current frame (docs/driving-score.md) for the shown plan, the
// model's plan with its default settings and PDM-Closed, with every sub-score; each sub-score of
// the shown plan below 1 gives its reason in words, and a click on it draws that step in the
// scene (the failing corner, the projected TTC box, the progress along the route).
void draw_driving_score_panel(debug::Session& s, ViewState& v);

}  // namespace gw::viewer
