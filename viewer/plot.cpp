#include "plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "theme.hpp"

namespace gw::viewer {

namespace {

// A round tick step (1, 2 or 5 times a power of ten) giving about `target` ticks over `span`.
double tick_step(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * mag) return m * mag;
  }
  return 10 * mag;
}

constexpr float kLeft = 44, kBottom = 30, kRight = 8, kTop = 16;  // y label above the frame
constexpr float kTrackLeft = 200;  // a track's label column and its y ticks

// The x under the pointer while the plot is pressed (a click, or a drag that scrubs along x).
std::optional<double> clicked_x(const ImVec2& lo, const ImVec2& hi, double x0, double x1) {
  if (!ImGui::IsItemActive() || !ImGui::IsMouseDown(ImGuiMouseButton_Left)) return std::nullopt;
  const float mx = std::clamp(ImGui::GetIO().MousePos.x, lo.x, hi.x);
  return x0 + (mx - lo.x) / (hi.x - lo.x) * (x1 - x0);
}

void draw_cursor(ImDrawList* dl, const ImVec2& lo, const ImVec2& hi, double x, double x0,
                 double x1) {
  if (!std::isfinite(x) || x < x0 || x > x1) return;
  const float px = lo.x + static_cast<float>((x - x0) / (x1 - x0)) * (hi.x - lo.x);
  dl->AddLine(ImVec2(px, lo.y), ImVec2(px, hi.y), IM_COL32(255, 240, 80, 230), 2.0f);
}

}  // namespace

std::optional<double> draw_plot(const char* id, const ImVec2& size, const PlotAxes& axes,
                                const std::vector<PlotSeries>& series) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = 0, y1 = 0;
  for (const PlotSeries& s : series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (!(x1 > x0)) {
    x0 = 0;
    x1 = 1;
  }
  // Room for the markers at both ends (a scatter's extreme points, the last step of a curve).
  const double pad_x = 0.03 * (x1 - x0);
  x0 -= pad_x;
  x1 += pad_x;
  if (!(y1 > y0)) y1 = y0 + 1;
  const double pad = 0.06 * (y1 - y0);
  y1 += pad;
  if (y0 < 0) y0 -= pad;
  if (std::isfinite(axes.x_min) && std::isfinite(axes.x_max) && axes.x_max > axes.x_min) {
    x0 = axes.x_min;
    x1 = axes.x_max;
  }
  if (std::isfinite(axes.y_min) && std::isfinite(axes.y_max) && axes.y_max > axes.y_min) {
    y0 = axes.y_min;
    y1 = axes.y_max;
  }

  const ImVec2 a = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float u = ui_scale();
  const float bottom = (axes.x_axis_labels ? kBottom : 3) * u;
  const float left = (axes.track ? kTrackLeft : kLeft) * u, top = (axes.track ? 3 : kTop) * u;
  const ImVec2 lo(a.x + left, a.y + top), hi(a.x + size.x - kRight * u, a.y + size.y - bottom);
  if (hi.x - lo.x < 20 || hi.y - lo.y < 12) return std::nullopt;
  const auto px = [&](double x, double y) {
    return ImVec2(lo.x + static_cast<float>((x - x0) / (x1 - x0)) * (hi.x - lo.x),
                  hi.y - static_cast<float>((y - y0) / (y1 - y0)) * (hi.y - lo.y));
  };
  const ImU32 grid = IM_COL32(70, 74, 82, 255), text = IM_COL32(170, 170, 170, 255);
  char buf[64];
  const double xs = tick_step(x1 - x0, 6);
  const double ys = tick_step(y1 - y0, std::clamp(static_cast<int>((hi.y - lo.y) / 22), 2, 4));
  for (double x = std::ceil(x0 / xs) * xs; x <= x1 + 1e-9; x += xs) {
    const ImVec2 p = px(x, y0);
    dl->AddLine(ImVec2(p.x, lo.y), ImVec2(p.x, hi.y), grid);
    if (!axes.x_axis_labels) continue;
    std::snprintf(buf, sizeof buf, "%g", std::abs(x) < 1e-12 ? 0.0 : x);
    dl->AddText(ImVec2(p.x - 6 * u, hi.y + 2 * u), text, buf);
  }
  // Numbers at least a line apart (a low track keeps its top and bottom ones).
  float last_label_y = 1e9f;
  for (double y = std::ceil(y0 / ys) * ys; y <= y1 + 1e-9; y += ys) {
    const ImVec2 p = px(x0, y);
    dl->AddLine(ImVec2(lo.x, p.y), ImVec2(hi.x, p.y), std::abs(y) < 1e-12 ? text : grid);
    if (last_label_y - p.y < 13 * u) continue;
    std::snprintf(buf, sizeof buf, "%g", std::abs(y) < 1e-12 ? 0.0 : y);
    dl->AddText(ImVec2(lo.x - (kLeft - 2) * u, p.y - 7 * u), text, buf);
    last_label_y = p.y;
  }
  dl->AddRect(lo, hi, grid);
  if (axes.x_axis_labels)
    dl->AddText(ImVec2(0.5f * (lo.x + hi.x) - 20 * u, hi.y + 15 * u), text, axes.x_label.c_str());
  if (axes.track) {
    dl->AddText(ImVec2(a.x + 2, 0.5f * (lo.y + hi.y) - 7 * u), text, axes.y_label.c_str());
  } else {
    dl->AddText(ImVec2(lo.x, a.y), text, axes.y_label.c_str());
  }

  dl->PushClipRect(lo, hi, true);
  for (const PlotSeries& s : series) {
    // A missing value (NaN) breaks the line: no segment is drawn across it.
    std::vector<ImVec2> run;
    auto flush = [&] {
      if (run.size() >= 2 && !s.markers_only)
        dl->AddPolyline(run.data(), static_cast<int>(run.size()), s.colour.packed(), 0, s.width);
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      const ImVec2 p = px(s.x[i], s.y[i]);
      run.push_back(p);
      // A track is read as a line: its points get no dots (hundreds a frame on a software
      // rasteriser); a plot's do.
      if (s.markers_only || !axes.track)
        dl->AddCircleFilled(p, s.markers_only ? s.width + 1.5f : s.width + 0.5f, s.colour.packed(),
                            8);
      if (i < s.point_labels.size() && !s.point_labels[i].empty())
        dl->AddText(ImVec2(p.x + 4, p.y - 13), s.colour.packed(), s.point_labels[i].c_str());
    }
    flush();
  }
  draw_cursor(dl, lo, hi, axes.cursor_x, x0, x1);
  dl->PopClipRect();

  const auto click = clicked_x(lo, hi, x0, x1);
  if (!hovered) return click;
  const ImVec2 m = ImGui::GetIO().MousePos;
  const PlotSeries* best = nullptr;
  std::size_t best_i = 0;
  float best_d = 1e9f;
  for (const PlotSeries& s : series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const ImVec2 p = px(s.x[i], s.y[i]);
      const float d = std::hypot(p.x - m.x, p.y - m.y);
      if (d < best_d) {
        best_d = d;
        best = &s;
        best_i = i;
      }
    }
  }
  if (best && best_d < 30) {
    dl->AddCircle(px(best->x[best_i], best->y[best_i]), 5, IM_COL32(255, 255, 255, 255));
    const std::string name =
        best_i < best->point_labels.size() && !best->point_labels[best_i].empty()
            ? best->name + " " + best->point_labels[best_i]
            : best->name;
    ImGui::SetTooltip("%s\n%s %.2f\n%s %.2f", name.c_str(), axes.x_label.c_str(), best->x[best_i],
                      axes.y_label.c_str(), best->y[best_i]);
  }
  return click;
}

std::optional<double> draw_band(const char* id, const ImVec2& size, const std::string& label,
                                double x0, double x1, double cursor_x,
                                const std::vector<BandSpan>& spans, bool track) {
  if (!(x1 > x0)) x1 = x0 + 1;
  const ImVec2 a = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float u = ui_scale();
  const ImVec2 lo(a.x + (track ? kTrackLeft : kLeft) * u, a.y + (track ? 2 : kTop) * u),
      hi(a.x + size.x - kRight * u, a.y + size.y - 2 * u);
  if (hi.x - lo.x < 20 || hi.y - lo.y < 4) return std::nullopt;
  const auto px = [&](double x) {
    return lo.x + static_cast<float>((x - x0) / (x1 - x0)) * (hi.x - lo.x);
  };
  const ImU32 grid = IM_COL32(70, 74, 82, 255), text = IM_COL32(170, 170, 170, 255);
  dl->AddText(track ? ImVec2(a.x + 2, 0.5f * (lo.y + hi.y) - 7 * u) : ImVec2(lo.x, a.y), text,
              label.c_str());
  const BandSpan* under = nullptr;
  const float mx = ImGui::GetIO().MousePos.x;
  for (const BandSpan& b : spans) {
    const float l = px(std::max(b.x0, x0)), r = px(std::min(b.x1, x1));
    if (r <= l) continue;
    dl->AddRectFilled(ImVec2(l, lo.y), ImVec2(r, hi.y), b.colour.packed());
    if (hovered && mx >= l && mx < r) under = &b;
  }
  dl->AddRect(lo, hi, grid);
  draw_cursor(dl, lo, hi, cursor_x, x0, x1);
  if (under) ImGui::SetTooltip("%s", under->name.c_str());
  return clicked_x(lo, hi, x0, x1);
}

}  // namespace gw::viewer
