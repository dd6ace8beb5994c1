#pragma once

#include "view_state.hpp"

namespace gw::viewer {

// Every shortcut and mouse action, over the panels; F1 or ? opens and closes it (Esc closes).
void draw_help_overlay(ViewState& v, float width, float height);

}  // namespace gw::viewer
