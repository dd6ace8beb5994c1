#include "file_actions.hpp"

#include <exception>
#include <filesystem>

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

bool open_any_file(debug::Session& s, ViewState& v, HostLink& h, const std::string& path) {
  const std::string ext = ".safetensors";
  const bool is_model =
      path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
  return is_model ? open_model_file(s, v, h, path) : open_scene_file(s, v, h, path);
}

}  // namespace gw::viewer
