#pragma once

#include "gw/map/road_map.hpp"
#include "gw/sim/ego_state.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::score {

// The ego's box from a rear-axle state (NAVSIM's state_array_to_coords_array): the centre
// rear_axle_to_center ahead of the axle, corners half a length and half a width from it.
struct EgoBox {
  map::Quad corners;
  Point2 centre;
  double radius = 0;  // half the diagonal
};
EgoBox ego_box(const sim::EgoSimState& s, const sim::VehicleParameters& v);

}  // namespace gw::score
