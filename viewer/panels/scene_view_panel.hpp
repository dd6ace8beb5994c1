#pragma once

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "panels/scene_picture.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// The bird's-eye or chase view of the current frame, with its toolbar. Split (ViewState::split):
// two pictures side by side, the shown plan on the left and the Compare panel's choice on the
// right, with one camera, frame and selection.
class SceneViewPanel {
 public:
  // The panel's content (the registry's window holds it).
  void draw(debug::Session& s, ViewState& v, HostLink& host);
  void set_meshes(const MeshLibrary* m) {
    main_.set_meshes(m);
    other_.set_meshes(m);
  }

 private:
  void toolbar(debug::Session& s, ViewState& v);
  void follow(const debug::Session& s, ViewState& v, float height);
  ScenePicture main_, other_;
};

}  // namespace gw::viewer
