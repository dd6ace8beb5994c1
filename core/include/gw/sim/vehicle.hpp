#pragma once

#include "gw/scene.hpp"

namespace gw::sim {

// nuPlan's vehicle parameters (nuplan/common/actor_state/vehicle_parameters.py): the box around
// the vehicle relative to its rear axle, which the tracker and the bicycle model steer.
struct VehicleParameters {
  double width = 2.297;         // m
  double front_length = 4.049;  // rear axle to front bumper
  double rear_length = 1.127;   // rear axle to rear bumper
  double wheel_base = 3.089;
  double cog_from_rear_axle = 1.67;
  double height = 1.777;

  double length() const { return front_length + rear_length; }
  // From the rear axle forward to the box's centre.
  double rear_axle_to_center() const { return length() / 2 - rear_length; }

  // The Chrysler Pacifica of nuPlan and NAVSIM (get_pacifica_parameters): 5.176 x 2.297 m.
  static VehicleParameters pacifica() { return {}; }
  // A vehicle of the scene's ego size with the Pacifica's proportions (rear axle, wheel base and
  // centre of gravity scaled with the length): scenes other than nuPlan's carry other egos.
  static VehicleParameters of_size(const BoxSize& size);
};

}  // namespace gw::sim
