#include "label_layout.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace gw::viewer {

namespace {

struct Rect {
  float x0, y0, x1, y1;
  bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

}  // namespace

std::vector<LabelPlacement> place_labels(const std::vector<LabelRequest>& labels, float width,
                                         float height, int always_up_to) {
  std::vector<LabelPlacement> out(labels.size());
  std::vector<std::size_t> order(labels.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return labels[a].priority < labels[b].priority;
  });
  // Offsets of the text's top left from the anchor, in units of (text width, text height) plus
  // pixels: beside the anchor first, then further out where a leader line is needed.
  struct Spot {
    float wx, hy, px, py;
    bool leader;
  };
  static constexpr std::array<Spot, 14> kSpots{{
      {0, -1, 6, 0, false},       // right, above (the default)
      {0, 0, 6, 2, false},        // right, below
      {-1, -1, -6, 0, false},     // left, above
      {-1, 0, -6, 2, false},      // left, below
      {-0.5f, -2, 0, -4, false},  // centred above
      {-0.5f, 1, 0, 4, false},    // centred below
      {0, -2, 24, -14, true},     // out to the right, up
      {0, 1, 24, 14, true},       // out to the right, down
      {-1, -2, -24, -14, true},
      {-1, 1, -24, 14, true},
      {0, -3, 40, -28, true},
      {0, 2, 40, 28, true},
      {-1, -3, -40, -28, true},
      {-1, 2, -40, 28, true},
  }};
  std::vector<Rect> placed;
  for (std::size_t i : order) {
    const LabelRequest& l = labels[i];
    if (l.anchor_x < 0 || l.anchor_y < 0 || l.anchor_x >= width || l.anchor_y >= height) continue;
    bool done = false;
    for (const Spot& s : kSpots) {
      const float x = l.anchor_x + s.wx * l.width + s.px;
      const float y = l.anchor_y + s.hy * l.height + s.py;
      const Rect r{x - 1, y, x + l.width + 1, y + l.height};
      if (r.x0 < 0 || r.y0 < 0 || r.x1 > width || r.y1 > height) continue;
      if (std::any_of(placed.begin(), placed.end(), [&](const Rect& p) { return p.overlaps(r); }))
        continue;
      out[i] = {true, x, y, s.leader};
      placed.push_back(r);
      done = true;
      break;
    }
    if (!done && l.priority < always_up_to) {
      const float x = l.anchor_x + 6, y = l.anchor_y - l.height;
      out[i] = {true, x, y, false};
      placed.push_back({x - 1, y, x + l.width + 1, y + l.height});
    }
  }
  return out;
}

}  // namespace gw::viewer
