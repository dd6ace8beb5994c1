#pragma once

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <vector>

#include "map/geometry.hpp"

namespace gw::geom {

// Polygons cut into tiles for fast point queries: a road of a kilometre is one polygon of a
// thousand vertices, and the score asks about a few thousand points per frame. Each polygon is
// halved (Boost.Geometry intersection with each half of its box) until a piece spans at most
// 20 m or has at most 24 vertices; an R-tree finds the few small pieces near a point. A point on a
// cut line lies on the boundary of two pieces and in neither: such points are decided on the whole
// polygon, so every answer is the whole polygon's.
class TiledPolygons {
 public:
  TiledPolygons() = default;
  explicit TiledPolygons(std::vector<BPolygon> polygons);

  std::size_t size() const { return polygons_.size(); }
  const BPolygon& polygon(std::size_t i) const { return polygons_[i]; }
  bool empty(std::size_t i) const { return polygons_[i].outer().empty(); }

  // Whether p lies strictly inside polygon i for some i with keep(i).
  template <class Keep>
  bool any_within(const BPoint& p, Keep keep) const {
    bool found = false;
    visit_within(p, [&](std::size_t i) {
      if (keep(i)) found = true;
      return !found;
    });
    return found;
  }
  // The polygons p lies strictly inside, each once.
  void within(const BPoint& p, std::vector<int>& out) const;
  // Whether the box touches polygon i.
  bool intersects(const QuadRing& box, std::size_t i) const;

 private:
  using Index = boost::geometry::index::rtree<std::pair<BBox, std::size_t>,
                                              boost::geometry::index::quadratic<16>>;
  struct Piece {
    BPolygon polygon;
    std::size_t owner;
  };
  // Calls visit(owner) for each polygon holding p until it returns false.
  template <class Visit>
  void visit_within(const BPoint& p, Visit visit) const;

  std::vector<BPolygon> polygons_;
  std::vector<Piece> pieces_;
  Index index_;
};

template <class Visit>
void TiledPolygons::visit_within(const BPoint& p, Visit visit) const {
  namespace bgi = boost::geometry::index;
  std::vector<std::size_t> on_cut;  // owners whose piece has p on its boundary
  bool go_on = true;
  // query() with an output iterator: the type-erased qbegin() iterator allocates on every call.
  index_.query(bgi::intersects(p), boost::iterators::make_function_output_iterator(
                                       [&](const std::pair<BBox, std::size_t>& v) {
                                         if (!go_on) return;
                                         const Piece& piece = pieces_[v.second];
                                         if (bg::within(p, piece.polygon)) {
                                           go_on = visit(piece.owner);
                                         } else if (bg::covered_by(p, piece.polygon)) {
                                           on_cut.push_back(piece.owner);
                                         }
                                       }));
  if (!go_on) return;
  std::sort(on_cut.begin(), on_cut.end());
  std::size_t last = static_cast<std::size_t>(-1);
  for (std::size_t owner : on_cut) {
    if (owner == last) continue;
    last = owner;
    if (bg::within(p, polygons_[owner]) && !visit(owner)) return;
  }
}

}  // namespace gw::geom
