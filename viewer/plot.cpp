#include "plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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

}  // namespace

void draw_plot(const char* id, const ImVec2& size, const PlotAxes& axes,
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
  if (!(y1 > y0)) y1 = y0 + 1;
  const double pad = 0.06 * (y1 - y0);
  y1 += pad;
  if (y0 < 0) y0 -= pad;

  const ImVec2 a = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float left = 44, bottom = 30, right = 8, top = 16;  // the y label sits above the frame
  const ImVec2 lo(a.x + left, a.y + top), hi(a.x + size.x - right, a.y + size.y - bottom);
  if (hi.x - lo.x < 20 || hi.y - lo.y < 20) return;
  const auto px = [&](double x, double y) {
    return ImVec2(lo.x + static_cast<float>((x - x0) / (x1 - x0)) * (hi.x - lo.x),
                  hi.y - static_cast<float>((y - y0) / (y1 - y0)) * (hi.y - lo.y));
  };
  const ImU32 grid = IM_COL32(70, 74, 82, 255), text = IM_COL32(170, 170, 170, 255);
  char buf[64];
  const double xs = tick_step(x1 - x0, 6), ys = tick_step(y1 - y0, 4);
  for (double x = std::ceil(x0 / xs) * xs; x <= x1 + 1e-9; x += xs) {
    const ImVec2 p = px(x, y0);
    dl->AddLine(ImVec2(p.x, lo.y), ImVec2(p.x, hi.y), grid);
    std::snprintf(buf, sizeof buf, "%g", std::abs(x) < 1e-12 ? 0.0 : x);
    dl->AddText(ImVec2(p.x - 6, hi.y + 2), text, buf);
  }
  for (double y = std::ceil(y0 / ys) * ys; y <= y1 + 1e-9; y += ys) {
    const ImVec2 p = px(x0, y);
    dl->AddLine(ImVec2(lo.x, p.y), ImVec2(hi.x, p.y), std::abs(y) < 1e-12 ? text : grid);
    std::snprintf(buf, sizeof buf, "%g", std::abs(y) < 1e-12 ? 0.0 : y);
    dl->AddText(ImVec2(a.x + 2, p.y - 7), text, buf);
  }
  dl->AddRect(lo, hi, grid);
  dl->AddText(ImVec2(0.5f * (lo.x + hi.x) - 20, hi.y + 15), text, axes.x_label.c_str());
  dl->AddText(ImVec2(lo.x, a.y), text, axes.y_label.c_str());

  dl->PushClipRect(lo, hi, true);
  for (const PlotSeries& s : series) {
    std::vector<ImVec2> pts;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) pts.push_back(px(s.x[i], s.y[i]));
    }
    if (pts.size() >= 2) {
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), s.colour.packed(), 0, s.width);
    }
    for (const ImVec2& p : pts) dl->AddCircleFilled(p, s.width + 0.5f, s.colour.packed());
  }
  dl->PopClipRect();

  if (!hovered) return;
  const ImVec2 m = ImGui::GetIO().MousePos;
  const PlotSeries* best = nullptr;
  std::size_t best_i = 0;
  float best_d = 1e9f;
  for (const PlotSeries& s : series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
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
    ImGui::SetTooltip("%s\n%s %.2f\n%s %.2f", best->name.c_str(), axes.x_label.c_str(),
                      best->x[best_i], axes.y_label.c_str(), best->y[best_i]);
  }
}

}  // namespace gw::viewer
