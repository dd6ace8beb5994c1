#pragma once

#include <imgui.h>

#include <vector>

#include "gw/debug/session.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// The bird's-eye or chase view of the current frame, rendered offscreen and shown as an image,
// with labels and a legend on top. Wheel zooms, left-drag pans, right-drag rotates, a click
// inspects the nearest agent.
class SceneViewPanel {
 public:
  void draw(debug::Session& s, ViewState& v);
  void set_meshes(const MeshLibrary* m) { renderer_.set_meshes(m); }

 private:
  void toolbar(ViewState& v);
  void follow(const debug::Session& s, ViewState& v, float height);
  void interact(const debug::Session& s, ViewState& v, const ImVec2& origin, const ImVec2& size);
  void overlay_text(const debug::Session& s, const ViewState& v, const ImVec2& origin,
                    const ImVec2& size);

  RenderTarget target_;
  SceneRenderer renderer_;
  std::vector<SceneLabel> labels_;
};

}  // namespace gw::viewer
