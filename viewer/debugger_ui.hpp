#pragma once

#include <string>
#include <vector>

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "panel_registry.hpp"
#include "panels/menu_bar.hpp"
#include "render/mesh_library.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Builds one UI frame of the debugger: the menu bar and every shown panel at its place in the
// layout. The host (window or snapshot) calls it between ImGui::NewFrame and ImGui::Render; it
// needs a current GL context because the scene view renders offscreen while the frame is built.
class DebuggerUi {
 public:
  // Agent meshes come from ASSETS_DIR/meshes; without them agents are boxes.
  explicit DebuggerUi(const std::string& assets_dir);
  void draw(debug::Session& s, ViewState& v, HostLink& host, float width, float height, double dt);

  // The first of `ids` that names no panel, or "".
  std::string unknown_panel(const std::vector<std::string>& ids) const;
  std::string panel_ids() const;  // comma-separated, for messages

 private:
  MeshLibrary meshes_;
  MenuBar menu_bar_;
  std::vector<PanelSpec> panels_;
  bool reported_meshes_ = false;
  std::string reported_problem_;  // the session's plan problem already in the status line
};

}  // namespace gw::viewer
