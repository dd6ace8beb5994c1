#include "layout.hpp"

#include <algorithm>

namespace gw::viewer {

namespace {

Layout tiles(float width, float height, PanelSet panels) {
  Layout l;
  if (panels == PanelSet::SceneOnly) {
    l.scene = {0, 0, width, height, true};
    return l;
  }
  const float side = std::max(260.0f, 0.2f * width);
  const float scene_w = std::max(200.0f, width - 2 * side);
  const float timeline_h = 64;  // title, controls and a status line
  const float top_h = std::max(200.0f, 0.64f * height);
  const float bottom_y = top_h + timeline_h;
  const float bottom_h = std::max(60.0f, height - bottom_y);
  l.scene = {0, 0, scene_w, top_h, true};
  l.parameters = {scene_w, 0, side, 0.52f * top_h, true};
  l.inspector = {scene_w, 0.52f * top_h, side, 0.48f * top_h, true};
  l.attention = {scene_w + side, 0, side, 0.46f * top_h, true};
  l.importance = {scene_w + side, 0.46f * top_h, side, 0.54f * top_h, true};
  l.timeline = {0, top_h, width, timeline_h, true};
  const float ws_w = 0.36f * width, m_w = 0.24f * width, c_w = 0.2f * width;
  l.world_state = {0, bottom_y, ws_w, bottom_h, true};
  l.metrics = {ws_w, bottom_y, m_w, bottom_h, true};
  l.compare = {ws_w + m_w, bottom_y, c_w, bottom_h, true};
  const float f_x = ws_w + m_w + c_w, f_w = width - f_x;
  l.failures = {f_x, bottom_y, f_w, 0.6f * bottom_h, true};
  l.bookmarks = {f_x, bottom_y + 0.6f * bottom_h, f_w, 0.4f * bottom_h, true};
  return l;
}

}  // namespace

Layout compute_layout(float width, float height, float top, PanelSet panels) {
  Layout l = tiles(width, height - top, panels);
  for (PanelRect* r :
       {&l.scene, &l.parameters, &l.inspector, &l.attention, &l.importance, &l.timeline,
        &l.world_state, &l.metrics, &l.compare, &l.failures, &l.bookmarks})
    r->y += top;
  return l;
}

}  // namespace gw::viewer
