#pragma once

#include <string>

#include "view_options.hpp"

namespace gw::app {

// The interactive debugger: a GLFW window with an OpenGL 3.3 core context running the same UI as
// the snapshot mode. With `screenshot_and_exit`, it draws a few frames in the real window, saves
// them as that PNG and closes (for scripted checks under Xvfb). Returns the exit code.
int run_window(const ViewOptions& view, const std::string& screenshot_and_exit);

}  // namespace gw::app
