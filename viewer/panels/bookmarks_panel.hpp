#pragma once

#include <string>
#include <vector>

#include "gw/debug/bookmarks.hpp"
#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Bookmarks of the open scene (frame, parameters, flow time and a note), kept beside the scene
// file; click one to go back to it.
class BookmarksPanel {
 public:
  void draw(debug::Session& s, ViewState& v);

 private:
  void reload(ViewState& v);
  void save(ViewState& v);
  std::string scene_path_;  // whose bookmarks are loaded
  std::vector<debug::Bookmark> marks_;
  char note_[256] = {};
};

}  // namespace gw::viewer
