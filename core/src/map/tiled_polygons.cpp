#include "map/tiled_polygons.hpp"

#include <algorithm>
#include <cmath>

namespace gw::geom {

namespace {

constexpr double kTile = 20.0;         // a piece's longer side at most
constexpr std::size_t kVertices = 24;  // or at most this many vertices
// Cuts are offset from the middle so that map coordinates, often whole or rounded to a
// millimetre, do not fall on one.
constexpr double kOffset = 0.0123456789;

// Halves `poly` across the longer side of its envelope, recursively, until the pieces are small.
void split(const BPolygon& poly, std::size_t owner, int depth,
           std::vector<std::pair<BPolygon, std::size_t>>& out) {
  const BBox env = bg::return_envelope<BBox>(poly);
  const double w = env.max_corner().x() - env.min_corner().x();
  const double h = env.max_corner().y() - env.min_corner().y();
  if (poly.outer().size() <= kVertices || std::max(w, h) <= kTile || depth > 24) {
    out.emplace_back(poly, owner);
    return;
  }
  BBox a = env, b = env;
  if (w >= h) {
    const double cut = env.min_corner().x() + w / 2 + kOffset;
    a.max_corner().x(cut);
    b.min_corner().x(cut);
  } else {
    const double cut = env.min_corner().y() + h / 2 + kOffset;
    a.max_corner().y(cut);
    b.min_corner().y(cut);
  }
  for (const BBox& half : {a, b}) {
    bg::model::multi_polygon<BPolygon> cut;
    bg::intersection(poly, half, cut);
    for (const BPolygon& piece : cut) split(piece, owner, depth + 1, out);
  }
}

}  // namespace

TiledPolygons::TiledPolygons(std::vector<BPolygon> polygons) : polygons_(std::move(polygons)) {
  std::vector<std::pair<BPolygon, std::size_t>> pieces;
  for (std::size_t i = 0; i < polygons_.size(); ++i) {
    const BPolygon& poly = polygons_[i];
    if (poly.outer().empty()) continue;
    // A polygon Boost cannot cut reliably stays whole.
    if (!bg::is_valid(poly)) {
      pieces.emplace_back(poly, i);
      continue;
    }
    split(poly, i, 0, pieces);
  }
  std::vector<std::pair<BBox, std::size_t>> boxes;
  for (auto& [polygon, owner] : pieces) {
    boxes.emplace_back(bg::return_envelope<BBox>(polygon), pieces_.size());
    pieces_.push_back({std::move(polygon), owner});
  }
  index_ = Index(boxes.begin(), boxes.end());
}

void TiledPolygons::within(const BPoint& p, std::vector<int>& out) const {
  out.clear();
  visit_within(p, [&](std::size_t owner) {
    if (std::find(out.begin(), out.end(), static_cast<int>(owner)) == out.end())
      out.push_back(static_cast<int>(owner));
    return true;
  });
}

bool TiledPolygons::intersects(const QuadRing& box, std::size_t i) const {
  namespace bgi = boost::geometry::index;
  if (polygons_[i].outer().empty()) return false;
  const BBox env = bg::return_envelope<BBox>(box);
  bool found = false;
  index_.query(bgi::intersects(env), boost::iterators::make_function_output_iterator(
                                         [&](const std::pair<BBox, std::size_t>& v) {
                                           const Piece& piece = pieces_[v.second];
                                           if (!found && piece.owner == i)
                                             found = bg::intersects(box, piece.polygon);
                                         }));
  return found;
}

}  // namespace gw::geom
