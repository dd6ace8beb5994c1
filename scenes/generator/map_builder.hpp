#pragma once

#include <vector>

#include "gw/scene.hpp"
#include "path.hpp"

namespace gw::gen {

// Collects map elements with sequential ids, with helpers that derive them from a lane path.
class MapBuilder {
 public:
  static constexpr double kMaxPieceLength = 40.0;

  void add(MapElementType type, std::vector<Point2> points);
  void centerline(const Path& p, double lateral, double s0, double s1);
  void divider(const Path& p, double lateral, double s0, double s1);
  void boundary(const Path& p, double lateral, double s0, double s1);
  // Crosswalk across a path at arc length s, `width` metres wide, from lateral `left` to `right`.
  void crosswalk(const Path& p, double s, double width, double left, double right);
  // Returns the stop line's id (for the signal that controls it).
  std::int64_t stop_line(const Path& p, double s, double left, double right);
  std::vector<MapElement> take() { return std::move(elements_); }

 private:
  std::vector<MapElement> elements_;
};

}  // namespace gw::gen
