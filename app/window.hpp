#pragma once

#include "view_options.hpp"

namespace gw::app {

// The interactive debugger: a GLFW window with an OpenGL 3.3 core context running the same UI as
// the snapshot mode. Returns the process exit code.
int run_window(const ViewOptions& view);

}  // namespace gw::app
