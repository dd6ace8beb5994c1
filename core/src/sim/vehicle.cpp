#include "gw/sim/vehicle.hpp"

#include <cmath>

namespace gw::sim {

VehicleParameters VehicleParameters::of_size(const BoxSize& size) {
  const VehicleParameters p = pacifica();
  if (!(size.length > 0) || !(size.width > 0)) return p;
  const double k = size.length / p.length();
  VehicleParameters v;
  v.width = size.width;
  v.front_length = p.front_length * k;
  v.rear_length = p.rear_length * k;
  v.wheel_base = p.wheel_base * k;
  v.cog_from_rear_axle = p.cog_from_rear_axle * k;
  v.height = size.height > 0 ? size.height : p.height;
  return v;
}

}  // namespace gw::sim
