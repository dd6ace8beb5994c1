#include "layout.hpp"

#include <algorithm>
#include <cmath>

namespace gw::viewer {

namespace {

constexpr float kTimelineH = 64;  // title, controls and a status line

float pick(float split, float fallback) {
  return split > 0 ? split : fallback;
}

// The tile borders in display pixels (below the menu bar).
struct Grid {
  float scene_w, side_a, side_b, top_h, timeline_h, tracks_h, bottom_y, bottom_h;
  float col[4];  // x of each bottom column's left edge
};

Grid grid(float width, float height, bool tracks, const LayoutSplits& s, float scale) {
  Grid g{};
  g.timeline_h = kTimelineH * scale;
  const float side = std::max(260.0f, 0.2f * width);
  g.scene_w = std::clamp(pick(s.scene, 1.0f - 2 * side / width) * width, 200.0f,
                         std::max(200.0f, width - 2 * 120.0f));
  const float rest = width - g.scene_w;
  g.side_a = std::clamp(s.right > 0 ? s.right * width - g.scene_w : 0.5f * rest, 120.0f,
                        std::max(120.0f, rest - 120.0f));
  g.side_b = std::max(0.0f, rest - g.side_a);
  g.tracks_h = tracks
                   ? std::clamp(pick(s.tracks, std::max(150.0f, 0.2f * height) / height) * height,
                                60.0f, std::max(60.0f, 0.6f * height))
                   : 0.0f;
  g.top_h = std::clamp(pick(s.top, tracks ? 0.5f : 0.6f) * height, 200.0f,
                       std::max(200.0f, height - g.timeline_h - g.tracks_h - 100.0f));
  g.bottom_y = g.top_h + g.timeline_h + g.tracks_h;
  g.bottom_h = std::max(100.0f, height - g.bottom_y);
  const float defaults[3] = {0.34f, 0.6f, 0.8f};
  g.col[0] = 0;
  for (int i = 0; i < 3; ++i) {
    const float lo = g.col[i] + 80, hi = width - 80.0f * static_cast<float>(3 - i);
    g.col[i + 1] = std::clamp(pick(s.bottom[i], defaults[i]) * width, lo, std::max(lo, hi));
  }
  return g;
}

std::map<Tile, PanelPlace> tiles(float width, float height, bool tracks, const LayoutSplits& s,
                                 float scale) {
  const Grid g = grid(width, height, tracks, s, scale);
  using B = Border;
  std::map<Tile, PanelPlace> t;
  t[Tile::Scene] = {{0, 0, g.scene_w, g.top_h}, B::None, B::SceneRight, B::None, B::Top};
  t[Tile::Right] = {
      {g.scene_w, 0, g.side_a, g.top_h}, B::SceneRight, B::RightFarRight, B::None, B::Top};
  t[Tile::FarRight] = {
      {g.scene_w + g.side_a, 0, g.side_b, g.top_h}, B::RightFarRight, B::None, B::None, B::Top};
  t[Tile::Timeline] = {{0, g.top_h, width, g.timeline_h},
                       B::None,
                       B::None,
                       B::Top,
                       tracks ? B::None : B::TracksBottom};
  t[Tile::Tracks] = {
      {0, g.top_h + g.timeline_h, width, g.tracks_h}, B::None, B::None, B::None, B::TracksBottom};
  const Tile bottom[4] = {Tile::Bottom1, Tile::Bottom2, Tile::Bottom3, Tile::Bottom4};
  const Border between[3] = {B::Bottom1, B::Bottom2, B::Bottom3};
  for (int i = 0; i < 4; ++i) {
    const float x0 = g.col[i], x1 = i < 3 ? g.col[i + 1] : width;
    t[bottom[i]] = {{x0, g.bottom_y, x1 - x0, g.bottom_h},
                    i > 0 ? between[i - 1] : B::None,
                    i < 3 ? between[i] : B::None,
                    B::TracksBottom,
                    B::None};
  }
  return t;
}

}  // namespace

std::map<std::string, PanelPlace> compute_layout(float width, float height, float top,
                                                 const std::vector<const PanelSpec*>& shown,
                                                 const LayoutSplits& splits, float scale) {
  std::map<std::string, PanelPlace> out;
  if (shown.size() == 1 && shown.front()->tile == Tile::Scene) {
    out[shown.front()->id] = {{0, top, width, height - top}};
    return out;
  }
  const bool tracks = tracks_shown(shown);
  const std::map<Tile, PanelPlace> t = tiles(width, height - top, tracks, splits, scale);
  std::map<Tile, float> total, used;
  for (const PanelSpec* p : shown) total[p->tile] += p->weight;
  for (const PanelSpec* p : shown) {
    const PanelPlace& tile = t.at(p->tile);
    const PanelRect& r = tile.rect;
    const float y = r.y + r.h * used[p->tile] / total[p->tile];
    used[p->tile] += p->weight;
    PanelPlace place = tile;
    place.rect = {r.x, top + y, r.w, r.h * p->weight / total[p->tile]};
    // Inside a stack only the tile's own top and bottom edges lie on borders.
    if (used[p->tile] - p->weight > 0) place.top = Border::None;
    if (used[p->tile] < total[p->tile]) place.bottom = Border::None;
    out[p->id] = place;
  }
  return out;
}

bool tracks_shown(const std::vector<const PanelSpec*>& shown) {
  return std::any_of(shown.begin(), shown.end(),
                     [](const PanelSpec* p) { return p->tile == Tile::Tracks; });
}

LayoutSplits moved_splits(const LayoutSplits& splits, const PanelPlace& before,
                          const PanelRect& after, float width, float height, float top, bool tracks,
                          float scale) {
  const PanelRect& b = before.rect;
  const float h = height - top;
  const Grid g = grid(width, h, tracks, splits, scale);
  LayoutSplits s = splits;
  auto set = [&](Border border, float x_or_y) {
    switch (border) {
      case Border::SceneRight:  // the border between the right columns stays where it is
        s.scene = x_or_y / width;
        if (s.right <= 0) s.right = (g.scene_w + g.side_a) / width;
        break;
      case Border::RightFarRight:
        s.right = x_or_y / width;
        break;
      case Border::Top:
        s.top = (x_or_y - top) / h;
        break;
      case Border::TracksBottom:  // the tracks' height, or without them the top row's
        if (tracks) {
          s.tracks = std::max(0.01f, (x_or_y - top - g.top_h - g.timeline_h) / h);
        } else {
          s.top = (x_or_y - top - g.timeline_h) / h;
        }
        break;
      case Border::Bottom1:
      case Border::Bottom2:
      case Border::Bottom3:
        s.bottom[static_cast<int>(border) - static_cast<int>(Border::Bottom1)] = x_or_y / width;
        break;
      case Border::None:
        break;
    }
  };
  constexpr float kMoved = 2.5f;  // ImGui rounds window rectangles to whole pixels
  if (std::fabs(after.x - b.x) > kMoved) set(before.left, after.x);
  if (std::fabs((after.x + after.w) - (b.x + b.w)) > kMoved) set(before.right, after.x + after.w);
  if (std::fabs(after.y - b.y) > kMoved) set(before.top, after.y);
  if (std::fabs((after.y + after.h) - (b.y + b.h)) > kMoved) set(before.bottom, after.y + after.h);
  return s;
}

}  // namespace gw::viewer
