#pragma once

#include "eval_results.hpp"
#include "gw/debug/session.hpp"

namespace gw::viewer {

// The failure finder's tab for an evaluation's per-frame results: one row's worst frames over
// every scene of the run; a click opens that scene and frame with the row's settings.
// The "scenes..." popup (opened by the tab bar's button): where the scene files are.
void draw_scene_folder_popup(EvalResults& r);
void draw_results_failures(const debug::Session& s, EvalResults& r, const std::string& scene_path);

}  // namespace gw::viewer
