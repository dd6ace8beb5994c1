#pragma once

#include <vector>
#include "gw/debug/session.hpp"
#include "panels/file_dialog.hpp"

#include "host_link.hpp"
#include "panel_registry.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// File (open scene, open model, quit) and View (camera, overlays, panels) menus; returns its
// height.
class MenuBar {
 public:
  float draw(debug::Session& s, ViewState& v, HostLink& h, const std::vector<PanelSpec>& panels);

 private:
  enum class Pending { None, Scene, Model, Results };
  FileDialog dialog_;
  Pending pending_ = Pending::None;
};

}  // namespace gw::viewer
