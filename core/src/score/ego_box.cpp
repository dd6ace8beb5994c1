#include "gw/score/ego_box.hpp"

#include <cmath>

#include "gw/score/observation.hpp"

namespace gw::score {

EgoBox ego_box(const sim::EgoSimState& s, const sim::VehicleParameters& v) {
  const double d = v.rear_axle_to_center();
  const Pose centre{s.x + d * std::cos(s.heading), s.y + d * std::sin(s.heading), s.heading};
  EgoBox b;
  b.corners = box_corners(centre, v.length(), v.width);
  b.centre = {centre.x, centre.y};
  b.radius = 0.5 * std::hypot(v.length(), v.width);
  return b;
}

}  // namespace gw::score
