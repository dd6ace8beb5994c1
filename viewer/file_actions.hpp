#pragma once

#include <string>

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Opens a scene or a weight file into the session from the window (menu, dialog, drag and drop).
// A file that does not load leaves the session as it was and puts the loader's one-line error in
// the status line; returns whether it opened.
bool open_scene_file(debug::Session& s, ViewState& v, HostLink& h, const std::string& path);
bool open_model_file(debug::Session& s, ViewState& v, HostLink& h, const std::string& path);
// By file name: *.safetensors is a model, anything else a scene.
bool open_any_file(debug::Session& s, ViewState& v, HostLink& h, const std::string& path);

}  // namespace gw::viewer
