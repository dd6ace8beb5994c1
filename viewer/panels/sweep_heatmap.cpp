#include "panels/sweep_heatmap.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "panels/panel_common.hpp"
#include "theme.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

std::optional<HeatmapClick> draw_heatmap(
    const HeatmapSpec& spec, std::optional<std::pair<std::size_t, std::size_t>>* hovered) {
  const std::size_t nx = spec.x_labels.size(), ny = spec.y_labels.size();
  if (nx == 0 || ny == 0 || spec.values.size() != nx * ny) return std::nullopt;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float line = ImGui::GetTextLineHeight();
  float label_w = ImGui::CalcTextSize(spec.y_title.c_str()).x;
  for (const auto& l : spec.y_labels) label_w = std::max(label_w, ImGui::CalcTextSize(l.c_str()).x);
  label_w += 6 * ui_scale();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float avail = ImGui::GetContentRegionAvail().x - label_w;
  float cell_w = avail / static_cast<float>(nx);
  float cell_h = spec.height > 0 ? (spec.height - 2.5f * line) / static_cast<float>(ny) : cell_w;
  cell_h = std::min(cell_h, cell_w);
  const ImVec2 grid(origin.x + label_w, origin.y + line);  // the y title sits above the grid
  const float grid_h = cell_h * static_cast<float>(ny);
  dl->AddText(ImVec2(origin.x, origin.y), to_imu32(palette::kGroundTruth), spec.y_title.c_str());
  std::optional<HeatmapClick> clicked;
  const ImVec2 mouse = ImGui::GetMousePos();
  const bool window_hovered = ImGui::IsWindowHovered();
  if (hovered) hovered->reset();
  char text[32];
  for (std::size_t ix = 0; ix < nx; ++ix) {
    for (std::size_t iy = 0; iy < ny; ++iy) {
      // y grows upwards: the first value at the bottom.
      const ImVec2 a(grid.x + cell_w * static_cast<float>(ix),
                     grid.y + cell_h * static_cast<float>(ny - 1 - iy));
      const ImVec2 b(a.x + cell_w - 1, a.y + cell_h - 1);
      const double v = spec.values[ix * ny + iy];
      const bool finite = std::isfinite(v);
      const Rgba c = finite ? spec.colour(v) : palette::kGroundTruth.with_alpha(0.25f);
      dl->AddRectFilled(a, b, to_imu32(c));
      const int index = static_cast<int>(ix * ny + iy);
      if (index == spec.outlined) dl->AddRect(a, b, IM_COL32(255, 255, 255, 255), 0, 0, 2.5f);
      if (index == spec.starred)
        dl->AddCircleFilled(ImVec2(b.x - 5 * ui_scale(), a.y + 5 * ui_scale()), 3 * ui_scale(),
                            IM_COL32(255, 255, 255, 255));
      std::snprintf(text, sizeof text, finite ? spec.format : "n/a", v);
      ImVec2 size = ImGui::CalcTextSize(text);
      if (finite && size.x + 4 >= cell_w) {  // one decimal fewer where the cell is narrow
        std::snprintf(text, sizeof text, spec.narrow_format, v);
        size = ImGui::CalcTextSize(text);
      }
      if (size.x + 4 < cell_w && size.y + 2 < cell_h) {
        const float lum = 0.299f * c.r + 0.587f * c.g + 0.114f * c.b;
        dl->AddText(ImVec2(a.x + (cell_w - size.x) / 2, a.y + (cell_h - size.y) / 2),
                    lum > 0.55f ? IM_COL32(20, 20, 24, 255) : IM_COL32(235, 235, 240, 255), text);
      }
      probe::rect("sweep/cell/" + spec.x_labels[ix] + "/" + spec.y_labels[iy], a, b);
      const bool inside =
          mouse.x >= a.x && mouse.x < b.x + 1 && mouse.y >= a.y && mouse.y < b.y + 1;
      if (window_hovered && inside) {
        if (hovered) *hovered = std::make_pair(ix, iy);
        if (ImGui::IsMouseClicked(ImGuiMouseButton_Left))
          clicked = HeatmapClick{ix, iy, ImGui::GetIO().KeyShift};
      }
    }
  }
  for (std::size_t iy = 0; iy < ny; ++iy) {
    const float y = grid.y + cell_h * (static_cast<float>(ny - 1 - iy) + 0.5f) - line / 2;
    const float w = ImGui::CalcTextSize(spec.y_labels[iy].c_str()).x;
    dl->AddText(ImVec2(grid.x - w - 4 * ui_scale(), y), to_imu32(palette::kGroundTruth),
                spec.y_labels[iy].c_str());
  }
  for (std::size_t ix = 0; ix < nx; ++ix) {
    const float w = ImGui::CalcTextSize(spec.x_labels[ix].c_str()).x;
    const float x = grid.x + cell_w * (static_cast<float>(ix) + 0.5f) - w / 2;
    dl->AddText(ImVec2(x, grid.y + grid_h + 2), to_imu32(palette::kGroundTruth),
                spec.x_labels[ix].c_str());
  }
  const float xt = ImGui::CalcTextSize(spec.x_title.c_str()).x;
  dl->AddText(
      ImVec2(grid.x + (cell_w * static_cast<float>(nx) - xt) / 2, grid.y + grid_h + line + 2),
      to_imu32(palette::kGroundTruth), spec.x_title.c_str());
  ImGui::Dummy(ImVec2(label_w + cell_w * static_cast<float>(nx), line + grid_h + 2 * line + 4));
  return clicked;
}

}  // namespace gw::viewer
