#pragma once

namespace gw::viewer {

// Where the borders between the tiles sit, as fractions of the display; the user moves them by
// dragging a panel's edge, and they are kept in state.json. 0 means the default.
struct LayoutSplits {
  float scene = 0;              // the scene view's right edge (default: all but two 20 % columns)
  float right = 0;              // the border between the two right columns
  float top = 0;                // height of the top row (scene view and the right columns)
  float tracks = 0;             // height of the per-agent tracks, when shown
  float bottom[3] = {0, 0, 0};  // the three borders between the bottom columns, left to right
  bool operator==(const LayoutSplits&) const = default;
};

}  // namespace gw::viewer
