#pragma once

#include <imgui.h>

#include <string>
#include <vector>

#include "render/colour.hpp"

namespace gw::viewer {

// One line of a plot: points (x[i], y[i]) in data units.
struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  Rgba colour;
  float width = 1.5f;
};

struct PlotAxes {
  std::string x_label, y_label;  // with units: "t (s)", "speed (m/s)"
};

// A line plot in the next `size` of the window: axes with ticks at round values and unit labels,
// the series, and a hover read-out of the nearest point ("name: t 2.5 s, 7.1 m/s"). The ranges
// fit the data (y always includes 0). The one plotting helper every panel draws with.
void draw_plot(const char* id, const ImVec2& size, const PlotAxes& axes,
               const std::vector<PlotSeries>& series);

}  // namespace gw::viewer
