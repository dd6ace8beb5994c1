#pragma once

#include <vector>
#include "gw/debug/session.hpp"
#include "panels/file_dialog.hpp"

#include "host_link.hpp"
#include "panel_registry.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// File (open scene, open model, quit) and View (camera, overlays, panels) menus; returns its
// height. Its keys (Ctrl+O, Ctrl+Q, Ctrl+Z, Ctrl+Y) work also where the bar is not shown
// (`shown` false: a window of one panel), and then it returns 0.
class MenuBar {
 public:
  float draw(debug::Session& s, ViewState& v, HostLink& h, const std::vector<PanelSpec>& panels,
             bool shown = true);

 private:
  enum class Pending { None, Scene, Model, Results };
  FileDialog dialog_;
  Pending pending_ = Pending::None;
};

}  // namespace gw::viewer
