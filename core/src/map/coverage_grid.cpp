#include "map/coverage_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gw::geom {

namespace {

// Whether segment a-b meets the box [x0, x1] x [y0, y1] (Liang-Barsky clipping).
bool segment_meets_box(const BPoint& a, const BPoint& b, double x0, double y0, double x1,
                       double y1) {
  double t0 = 0, t1 = 1;
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const auto clip = [&](double p, double q) {
    if (p == 0) return q >= 0;
    const double r = q / p;
    if (p < 0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
    return true;
  };
  return clip(-dx, a.x() - x0) && clip(dx, x1 - a.x()) && clip(-dy, a.y() - y0) &&
         clip(dy, y1 - a.y());
}

template <class Visit>
void for_each_ring(const BPolygon& p, Visit visit) {
  visit(p.outer());
  for (const auto& inner : p.inners()) visit(inner);
}

}  // namespace

CoverageGrid::CoverageGrid(const std::vector<BPolygon>& polygons, double min_cell,
                           std::size_t max_cells) {
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x;
  double hi_x = -lo_x, hi_y = -lo_x;
  for (const BPolygon& p : polygons) {
    for (const BPoint& q : p.outer()) {
      lo_x = std::min(lo_x, q.x());
      lo_y = std::min(lo_y, q.y());
      hi_x = std::max(hi_x, q.x());
      hi_y = std::max(hi_y, q.y());
    }
  }
  if (!(lo_x <= hi_x && lo_y <= hi_y)) return;
  const double w = hi_x - lo_x, h = hi_y - lo_y;
  cell_ = std::max(min_cell, std::sqrt(w * h / static_cast<double>(max_cells)));
  // A cell of margin on each side, and never more than max_cells cells.
  while (true) {
    nx_ = static_cast<std::size_t>(std::ceil(w / cell_)) + 2;
    ny_ = static_cast<std::size_t>(std::ceil(h / cell_)) + 2;
    if (nx_ * ny_ <= max_cells) break;
    cell_ *= 1.25;
  }
  x0_ = lo_x - cell_;
  y0_ = lo_y - cell_;
  cells_.assign(nx_ * ny_, kOutside);
  std::vector<int> boundary_of(nx_ * ny_, -1);  // the last polygon whose boundary crosses a cell
  const double eps = cell_ * 1e-6;
  const auto column = [&](double x) {
    return std::clamp<long>(static_cast<long>(std::floor((x - x0_) / cell_)), 0,
                            static_cast<long>(nx_) - 1);
  };
  const auto row = [&](double y) {
    return std::clamp<long>(static_cast<long>(std::floor((y - y0_) / cell_)), 0,
                            static_cast<long>(ny_) - 1);
  };
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const BPolygon& poly = polygons[i];
    if (poly.outer().size() < 4) continue;
    const int id = static_cast<int>(i);
    BBox box;
    bg::envelope(poly, box);
    if (!bg::is_valid(poly)) {
      // Its inside is not well defined: every cell it spans is decided exactly.
      for (long y = row(box.min_corner().y()); y <= row(box.max_corner().y()); ++y) {
        for (long x = column(box.min_corner().x()); x <= column(box.max_corner().x()); ++x) {
          std::uint8_t& c = cells_[static_cast<std::size_t>(y) * nx_ + static_cast<std::size_t>(x)];
          if (c != kInside) c = kBoundary;
        }
      }
      continue;
    }
    // Cells a boundary edge meets (the cell widened by a hair).
    for_each_ring(poly, [&](const auto& ring) {
      for (std::size_t e = 0; e + 1 < ring.size(); ++e) {
        const BPoint &a = ring[e], &b = ring[e + 1];
        for (long y = row(std::min(a.y(), b.y()) - eps); y <= row(std::max(a.y(), b.y()) + eps);
             ++y) {
          for (long x = column(std::min(a.x(), b.x()) - eps);
               x <= column(std::max(a.x(), b.x()) + eps); ++x) {
            const double cx = x0_ + static_cast<double>(x) * cell_;
            const double cy = y0_ + static_cast<double>(y) * cell_;
            if (!segment_meets_box(a, b, cx - eps, cy - eps, cx + cell_ + eps, cy + cell_ + eps))
              continue;
            const std::size_t k = static_cast<std::size_t>(y) * nx_ + static_cast<std::size_t>(x);
            boundary_of[k] = id;
            if (cells_[k] != kInside) cells_[k] = kBoundary;
          }
        }
      }
    });
    // The other cells of its box: inside when a scan line through their centre says so.
    std::vector<double> crossings;
    for (long y = row(box.min_corner().y()); y <= row(box.max_corner().y()); ++y) {
      const double sy = y0_ + (static_cast<double>(y) + 0.5) * cell_;
      crossings.clear();
      for_each_ring(poly, [&](const auto& ring) {
        for (std::size_t e = 0; e + 1 < ring.size(); ++e) {
          const BPoint &a = ring[e], &b = ring[e + 1];
          if ((a.y() <= sy) == (b.y() <= sy)) continue;
          crossings.push_back(a.x() + (sy - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
        }
      });
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t c = 0; c + 1 < crossings.size(); c += 2) {
        const long first = static_cast<long>(std::ceil((crossings[c] - x0_) / cell_ - 0.5));
        const long last = static_cast<long>(std::floor((crossings[c + 1] - x0_) / cell_ - 0.5));
        for (long x = std::max(first, 0L); x <= std::min(last, static_cast<long>(nx_) - 1); ++x) {
          const std::size_t k = static_cast<std::size_t>(y) * nx_ + static_cast<std::size_t>(x);
          if (boundary_of[k] != id) cells_[k] = kInside;
        }
      }
    }
  }
}

}  // namespace gw::geom
