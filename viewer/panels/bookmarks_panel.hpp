#pragma once

#include <string>
#include <vector>

#include "gw/debug/bookmarks.hpp"
#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Bookmarks of the open scene (frame, parameters, flow time and a note), kept beside the scene
// file; click one to go back to it.
class BookmarksPanel {
 public:
  void draw(debug::Session& s, ViewState& v, HostLink& h);

 private:
  void reload(const ViewState& v, HostLink& h);
  void save(HostLink& h);
  std::string scene_path_;  // whose bookmarks are loaded
  std::vector<debug::Bookmark> marks_;
  char note_[256] = {};
  bool unreadable_ = false;  // the file beside the scene did not load
  // ... because of a version or fields this gwdebug does not know: never rewritten.
  std::string foreign_;
};

}  // namespace gw::viewer
