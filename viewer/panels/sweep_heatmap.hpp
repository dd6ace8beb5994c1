#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/colour.hpp"

namespace gw::viewer {

// A grid of values over two axes, drawn into the current window: x values along the bottom,
// y values up the left, the axis titles with their units, one coloured cell per value (NaN:
// grey, "n/a"), the value written in each cell that is large enough.
struct HeatmapSpec {
  std::string x_title, y_title;
  std::vector<std::string> x_labels, y_labels;
  std::vector<double> values;  // values[ix * ny + iy]
  std::function<Rgba(double)> colour;
  const char* format = "%.2f";
  const char* narrow_format = "%.1f";  // where `format` does not fit the cell
  int outlined = -1;  // a cell drawn with a white frame (the current settings), -1: none
  int starred = -1;   // the best cell, marked with a dot
  float height = 0;   // pixels; 0: square cells in the width available
};

struct HeatmapClick {
  std::size_t ix, iy;
  bool shift;
};

// Draws the map; returns the cell clicked this frame. `hovered` receives the cell under the mouse.
std::optional<HeatmapClick> draw_heatmap(
    const HeatmapSpec& spec, std::optional<std::pair<std::size_t, std::size_t>>* hovered);

}  // namespace gw::viewer
