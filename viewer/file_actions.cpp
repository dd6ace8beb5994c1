#include "file_actions.hpp"

#include <exception>
#include <memory>

#include "gw/scene_io.hpp"

namespace gw::viewer {

bool open_scene_file(debug::Session& s, ViewState& v, const std::string& path) {
  try {
    auto scene = std::make_shared<Scene>(load_scene(path));
    if (scene->frames.empty()) {
      v.status = "error: " + path + ": frames: the scene has no frames";
      return false;
    }
    s.set_scene(std::move(scene));
    s.set_frame(s.frame_count() / 2);
    v.selected_agent.reset();
    v.playing = false;
    v.scene_path = path;
    v.status = "opened " + path;
    return true;
  } catch (const std::exception& e) {
    v.status = std::string("error: ") + e.what();
    return false;
  }
}

bool open_model_file(debug::Session& s, ViewState& v, const std::string& path) {
  try {
    s.set_model(model::ModelWeights::load(path));
    v.model_path = path;
    v.status = "loaded model " + path;
    return true;
  } catch (const std::exception& e) {
    v.status = std::string("error: ") + e.what();
    return false;
  }
}

bool open_any_file(debug::Session& s, ViewState& v, const std::string& path) {
  const std::string ext = ".safetensors";
  const bool is_model =
      path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
  return is_model ? open_model_file(s, v, path) : open_scene_file(s, v, path);
}

}  // namespace gw::viewer
