#pragma once

#include <string>
#include <vector>

namespace gw::viewer {

// What the UI and its host (the window or the snapshot) tell each other each frame, apart from
// what the user is looking at (ViewState).
struct HostLink {
  // UI -> user: the last message for the status line (errors included).
  std::string status;
  // Host -> UI: files dropped on the window, opened on the next frame.
  std::vector<std::string> dropped_files;
  // Host -> UI: the window's last frame, from building the UI to the buffer swap.
  double frame_ms = 0;
  // Host -> UI: F1 was pressed (the window reads function keys; the UI has no key codes for them).
  bool help_key = false;
  // UI -> host: close the window.
  bool quit_requested = false;
  // UI -> host: a panel wants another frame soon (the window would otherwise sleep).
  bool redraw_requested = false;
  // Host -> UI: pictures saved with F12 so far.
  int screenshots = 0;
};

}  // namespace gw::viewer
