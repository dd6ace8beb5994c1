#pragma once

#include <imgui.h>

#include <limits>
#include <optional>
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
  bool markers_only = false;  // dots without a line (events: collisions; a scatter)
  std::vector<std::string> point_labels = {};  // optional: a name per point, drawn beside it
};

struct PlotAxes {
  std::string x_label, y_label;                                // with units: "t (s)", "speed (m/s)"
  double cursor_x = std::numeric_limits<double>::quiet_NaN();  // a vertical line: "now"
  double y_min = std::numeric_limits<double>::quiet_NaN();     // fixed y range when both set
  double y_max = std::numeric_limits<double>::quiet_NaN();
  double x_min = std::numeric_limits<double>::quiet_NaN();  // fixed x range when both set (plots
  double x_max = std::numeric_limits<double>::quiet_NaN();  // stacked over one time axis)
  bool x_axis_labels = true;  // false: the x ticks' numbers and label are left to a plot below
  // A track (rows stacked over one time axis): the y label sits in a wide left margin beside the
  // frame instead of above it.
  bool track = false;
};

// One span of a state band: [x0, x1) drawn in `colour`, named in the hover read-out.
struct BandSpan {
  double x0, x1;
  Rgba colour;
  std::string name;
};

// A line plot in the next `size` of the window: axes with ticks at round values and unit labels,
// the series, and a hover read-out of the nearest point ("name: t 2.5 s, 7.1 m/s"). The ranges
// fit the data (y always includes 0) unless the axes fix y. The one plotting helper every panel
// draws with. Returns the x (data units) under the pointer while the plot is pressed: a click, or
// a drag that scrubs.
std::optional<double> draw_plot(const char* id, const ImVec2& size, const PlotAxes& axes,
                                const std::vector<PlotSeries>& series);
// A band of states along x (what something was at each time), in the same frame as draw_plot
// over [x0, x1] so that the two line up when stacked. Returns the clicked x.
// `track`: laid out as a track (see PlotAxes::track), to line up with the track plots.
std::optional<double> draw_band(const char* id, const ImVec2& size, const std::string& label,
                                double x0, double x1, double cursor_x,
                                const std::vector<BandSpan>& spans, bool track = false);

}  // namespace gw::viewer
