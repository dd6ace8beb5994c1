#include "layout.hpp"

#include <algorithm>

namespace gw::viewer {

namespace {

std::map<Tile, PanelRect> tiles(float width, float height) {
  const float side = std::max(260.0f, 0.2f * width);
  const float scene_w = std::max(200.0f, width - 2 * side);
  const float timeline_h = 64;  // title, controls and a status line
  const float top_h = std::max(200.0f, 0.6f * height);
  const float bottom_y = top_h + timeline_h;
  const float bottom_h = std::max(60.0f, height - bottom_y);
  const float ws_w = 0.3f * width, m_w = 0.3f * width, c_w = 0.2f * width;
  const float f_x = ws_w + m_w + c_w;
  return {{Tile::Scene, {0, 0, scene_w, top_h}},
          {Tile::Right, {scene_w, 0, side, top_h}},
          {Tile::FarRight, {scene_w + side, 0, side, top_h}},
          {Tile::Timeline, {0, top_h, width, timeline_h}},
          {Tile::Bottom1, {0, bottom_y, ws_w, bottom_h}},
          {Tile::Bottom2, {ws_w, bottom_y, m_w, bottom_h}},
          {Tile::Bottom3, {ws_w + m_w, bottom_y, c_w, bottom_h}},
          {Tile::Bottom4, {f_x, bottom_y, width - f_x, bottom_h}}};
}

}  // namespace

std::map<std::string, PanelRect> compute_layout(float width, float height, float top,
                                                const std::vector<const PanelSpec*>& shown) {
  std::map<std::string, PanelRect> out;
  if (shown.size() == 1 && shown.front()->tile == Tile::Scene) {
    out[shown.front()->id] = {0, top, width, height - top};
    return out;
  }
  const std::map<Tile, PanelRect> t = tiles(width, height - top);
  std::map<Tile, float> total, used;
  for (const PanelSpec* p : shown) total[p->tile] += p->weight;
  for (const PanelSpec* p : shown) {
    const PanelRect& r = t.at(p->tile);
    const float y = r.y + r.h * used[p->tile] / total[p->tile];
    used[p->tile] += p->weight;
    out[p->id] = {r.x, top + y, r.w, r.h * p->weight / total[p->tile]};
  }
  return out;
}

}  // namespace gw::viewer
