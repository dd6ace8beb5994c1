#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "map/geometry.hpp"

namespace gw::geom {

// A raster over some polygons that answers "strictly inside one of them?" for most points without
// a polygon test: a cell that no boundary crosses is wholly inside one polygon's interior or
// wholly outside all of them, decided once (a scan line through its centre). Cells a boundary
// crosses say nothing, and the caller decides exactly. The answers are the exact ones: only cells
// proven clear of every boundary (with a margin) answer.
class CoverageGrid {
 public:
  CoverageGrid() = default;
  // At most max_cells cells; the cell grows past min_cell metres to keep to it.
  explicit CoverageGrid(const std::vector<BPolygon>& polygons, double min_cell = 0.5,
                        std::size_t max_cells = 1u << 20);

  // true: strictly inside some polygon; false: outside all; nullopt: near a boundary.
  std::optional<bool> inside(double x, double y) const {
    if (cells_.empty()) return std::nullopt;
    const double fx = (x - x0_) / cell_, fy = (y - y0_) / cell_;
    if (!(fx >= 0 && fy >= 0 && fx < nx_ && fy < ny_)) return false;  // beyond every polygon
    const std::uint8_t c =
        cells_[static_cast<std::size_t>(fy) * nx_ + static_cast<std::size_t>(fx)];
    if (c == kInside) return true;
    if (c == kOutside) return false;
    return std::nullopt;
  }

 private:
  static constexpr std::uint8_t kOutside = 0, kInside = 1, kBoundary = 2;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> cells_;
};

}  // namespace gw::geom
