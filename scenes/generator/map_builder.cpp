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

std::int64_t MapBuilder::lane(const Path& p, double lateral, double s0, double s1, double width,
                              std::optional<double> speed_limit, bool intersection) {
  Lane l;
  l.id = kFirstLaneId + static_cast<std::int64_t>(graph_.lanes.size());
  l.centerline = p.offset_points(lateral, s0, s1, 2.0);
  l.left_boundary = p.offset_points(lateral + width / 2, s0, s1, 2.0);
  l.right_boundary = p.offset_points(lateral - width / 2, s0, s1, 2.0);
  l.speed_limit = speed_limit;
  l.intersection = intersection;
  graph_.lanes.push_back(std::move(l));
  return graph_.lanes.back().id;
}

std::int64_t MapBuilder::lane_through(const std::vector<Point2>& centerline, double width,
                                      std::optional<double> speed_limit, bool intersection) {
  return lane(Path(centerline), 0.0, 0.0, Path(centerline).length(), width, speed_limit,
              intersection);
}

Lane& MapBuilder::lane_by_id(std::int64_t id) {
  return graph_.lanes.at(static_cast<std::size_t>(id - kFirstLaneId));
}

void MapBuilder::connect(std::int64_t from, std::int64_t to) {
  lane_by_id(from).successors.push_back(to);
  lane_by_id(to).predecessors.push_back(from);
}

void MapBuilder::beside(std::int64_t left, std::int64_t right) {
  lane_by_id(right).left = LaneNeighbour{left, true};
  lane_by_id(left).right = LaneNeighbour{right, true};
}

void MapBuilder::opposite(std::int64_t a, std::int64_t b) {
  lane_by_id(a).left = LaneNeighbour{b, false};
  lane_by_id(b).left = LaneNeighbour{a, false};
}

void MapBuilder::area(AreaKind kind, std::vector<Point2> polygon) {
  graph_.drivable_area.push_back(
      {static_cast<std::int64_t>(graph_.drivable_area.size()), kind, std::move(polygon)});
}

void MapBuilder::road_area(const Path& p, double right, double left, double s0, double s1,
                           AreaKind kind) {
  std::vector<Point2> ring = p.offset_points(left, s0, s1, 2.0);
  std::vector<Point2> back = p.offset_points(right, s0, s1, 2.0);
  ring.insert(ring.end(), back.rbegin(), back.rend());
  area(kind, std::move(ring));
}

}  // namespace gw::gen
