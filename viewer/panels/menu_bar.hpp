#pragma once

#include "gw/debug/session.hpp"
#include "panels/file_dialog.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// File (open scene, open model, quit) and View (camera, overlays) menus; returns its height.
class MenuBar {
 public:
  float draw(debug::Session& s, ViewState& v);

 private:
  enum class Pending { None, Scene, Model };
  FileDialog dialog_;
  Pending pending_ = Pending::None;
};

}  // namespace gw::viewer
