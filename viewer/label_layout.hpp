#pragma once

#include <vector>

namespace gw::viewer {

// A text label to place on screen: the point it names, its text's size and how much it matters
// (lower is placed first: the ego, collision partners, the inspected agent, neighbours, ...).
struct LabelRequest {
  float anchor_x = 0, anchor_y = 0;
  float width = 0, height = 0;
  int priority = 0;
};

struct LabelPlacement {
  bool shown = false;
  float x = 0, y = 0;   // the text's top left
  bool leader = false;  // placed away from its anchor: draw a line back to it
};

// Places labels so that no two overlap, most important first: each tries spots around its anchor,
// near ones first, then farther ones (with a leader line). A label of priority below
// `always_up_to` that finds no free spot is still drawn at its first spot; any other is left out.
// Labels whose anchor is outside [0, width) x [0, height) are left out.
std::vector<LabelPlacement> place_labels(const std::vector<LabelRequest>& labels, float width,
                                         float height, int always_up_to);

}  // namespace gw::viewer
