#include "file_actions.hpp"

#include <exception>
#include <filesystem>

#include "eval_results.hpp"
#include "gw/eval/sweep_grid.hpp"

namespace gw::viewer {

bool open_scene_file(debug::Session& s, ViewState& v, HostLink& h, const std::string& path) {
  try {
    s.open_scene(path);
    v.selected_agent.reset();
    v.playing = false;
    v.scene_path = path;
    v.remember_file(std::filesystem::absolute(path).lexically_normal().string());
    // A camera panned or turned for the last scene points at nothing here: follow the new ego
    // again (the zoom is kept).
    const float zoom = v.camera.pixels_per_metre;
    v.camera = Camera{.mode = v.camera.mode};
    v.camera.pixels_per_metre = zoom;
    v.follow_ego = v.ego_up = true;
    h.status = "opened " + path;
    if (s.has_model()) {
      if (const std::string kept = debug::describe_changes(s.default_settings(), s.settings());
          !kept.empty())
        h.status += "; parameters kept from before (defaults -> now): " + kept;
    }
    return true;
  } catch (const std::exception& e) {
    h.status = std::string("error: ") + e.what();
    return false;
  }
}

bool open_model_file(debug::Session& s, ViewState& v, HostLink& h, const std::string& path) {
  try {
    s.open_model(path);
    v.model_path = path;
    v.remember_file(std::filesystem::absolute(path).lexically_normal().string());
    h.status = "loaded model " + path;
    return true;
  } catch (const std::exception& e) {
    h.status = std::string("error: ") + e.what();
    return false;
  }
}

bool open_results_file(ViewState& v, HostLink& h, const std::string& path) {
  try {
    v.eval_results = EvalResults::load(path);
    h.status = "opened " + std::to_string(v.eval_results->results().size()) +
               " per-frame results from " + path + " in the failure finder";
    return true;
  } catch (const std::exception& e) {
    h.status = std::string("error: ") + e.what();
    return false;
  }
}

bool open_any_file(debug::Session& s, ViewState& v, HostLink& h, const std::string& path) {
  const auto ends_with = [&](const std::string& ext) {
    return path.size() >= ext.size() &&
           path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
  };
  if (ends_with(".safetensors")) return open_model_file(s, v, h, path);
  if (ends_with(".csv")) return open_results_file(v, h, path);
  return open_scene_file(s, v, h, path);
}

void apply_result_jump(debug::Session& s, ViewState& v, HostLink& h) {
  if (!v.eval_results || !v.eval_results->pending_jump) return;
  EvalResults& er = *v.eval_results;
  const eval::FrameResult& r = er.results().at(*er.pending_jump);
  er.pending_jump.reset();
  const std::string path = er.find_scene(r.scene, v.scene_path);
  if (path.empty()) {
    h.status = "error: " + r.scene + ".gwscene.json is in neither " + er.scene_folder +
               " nor beside the results: set the scene folder in the failure finder";
    return;
  }
  std::error_code ec;
  if (v.scene_path.empty() || !std::filesystem::equivalent(path, v.scene_path, ec)) {
    if (!open_scene_file(s, v, h, path)) return;
  }
  if (r.frame >= s.frame_count()) {
    h.status = "error: " + path + " has " + std::to_string(s.frame_count()) +
               " frames; the results name frame " + std::to_string(r.frame);
    return;
  }
  std::string applied;
  if (!r.settings.empty() && s.has_model()) {
    try {
      const model::InferenceSettings wanted = eval::described_settings(r.settings, s.settings());
      if (!(wanted == s.settings())) {
        s.change_settings(wanted);
        applied = "; the row's settings applied (Ctrl+Z takes them back)";
      }
    } catch (const std::exception& e) {
      applied = std::string("; the row's settings do not apply: ") + e.what();
    }
  }
  s.set_frame(r.frame);
  h.status = r.scene + " frame " + std::to_string(r.frame) + " of row '" + r.method + "'" + applied;
}

}  // namespace gw::viewer
