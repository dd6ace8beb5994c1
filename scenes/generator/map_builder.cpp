#include "map_builder.hpp"

#include <cmath>

namespace gw::gen {

void MapBuilder::add(MapElementType type, std::vector<Point2> points) {
  if (points.size() < 2) return;
  // Long lines are cut into pieces of at most kMaxPieceLength so that a local map crop holds
  // elements of comparable size, as vectorised HD maps do.
  if (type == MapElementType::Crosswalk || type == MapElementType::StopLine) {
    elements_.push_back({static_cast<std::int64_t>(elements_.size()), type, std::move(points)});
    return;
  }
  std::vector<Point2> piece = {points.front()};
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
    piece.push_back(points[i]);
    if (length >= kMaxPieceLength && i + 1 < points.size()) {
      elements_.push_back({static_cast<std::int64_t>(elements_.size()), type, piece});
      piece = {points[i]};
      length = 0;
    }
  }
  if (piece.size() >= 2)
    elements_.push_back({static_cast<std::int64_t>(elements_.size()), type, piece});
}

void MapBuilder::centerline(const Path& p, double lateral, double s0, double s1) {
  add(MapElementType::LaneCenterline, p.offset_points(lateral, s0, s1, 2.0));
}

void MapBuilder::divider(const Path& p, double lateral, double s0, double s1) {
  add(MapElementType::LaneDivider, p.offset_points(lateral, s0, s1, 2.0));
}

void MapBuilder::boundary(const Path& p, double lateral, double s0, double s1) {
  add(MapElementType::RoadBoundary, p.offset_points(lateral, s0, s1, 2.0));
}

void MapBuilder::crosswalk(const Path& p, double s, double width, double left, double right) {
  auto corner = [&](double ds, double lat) {
    const Pose q = p.pose_at(s + ds, lat);
    return Point2{q.x, q.y};
  };
  add(MapElementType::Crosswalk, {corner(-width / 2, right), corner(width / 2, right),
                                  corner(width / 2, left), corner(-width / 2, left)});
}

std::int64_t MapBuilder::stop_line(const Path& p, double s, double left, double right) {
  const Pose a = p.pose_at(s, left), b = p.pose_at(s, right);
  add(MapElementType::StopLine, {{a.x, a.y}, {b.x, b.y}});
  return elements_.back().id;
}

}  // namespace gw::gen
