#pragma once

#include <string>

#include "gw/debug/session.hpp"
#include "panels/bookmarks_panel.hpp"
#include "panels/menu_bar.hpp"
#include "panels/scene_view_panel.hpp"
#include "render/mesh_library.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Builds one UI frame of the debugger: every panel at its place in the layout. The host (window
// or snapshot) calls it between ImGui::NewFrame and ImGui::Render; it needs a current GL context
// because the scene view renders offscreen while the frame is built.
class DebuggerUi {
 public:
  // Agent meshes come from ASSETS_DIR/meshes; without them agents are boxes.
  explicit DebuggerUi(const std::string& assets_dir);
  void draw(debug::Session& s, ViewState& v, float width, float height, double dt);

 private:
  MenuBar menu_bar_;
  BookmarksPanel bookmarks_;
  SceneViewPanel scene_view_;
  MeshLibrary meshes_;
  bool reported_meshes_ = false;
};

}  // namespace gw::viewer
