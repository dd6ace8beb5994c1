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
// An evaluation's per-frame CSV (eval --per-frame, eval merge) into the failure finder.
bool open_results_file(ViewState& v, HostLink& h, const std::string& path);
// By file name: *.safetensors is a model, *.csv evaluation results, anything else a scene.
bool open_any_file(debug::Session& s, ViewState& v, HostLink& h, const std::string& path);
// The results row the failure finder's user clicked, if any: opens its scene (found by name
// beside the results file, or in the scene folder), applies the row's settings, goes to the
// frame. Called at the start of a UI frame, so every panel draws the new scene.
void apply_result_jump(debug::Session& s, ViewState& v, HostLink& h);

}  // namespace gw::viewer
