#pragma once

#include "gw/sim/ego_state.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::sim {

// NAVSIM's kinematic bicycle model (batch_kinematic_bicycle.py, from nuPlan's
// KinematicBicycleModel): the rear axle is the reference point; commands pass a first-order lag
// (0.2 s for acceleration, 0.05 s for the steering angle), then one Euler step; the steering angle
// is clipped to ±pi/3 and lateral velocity is zero.
struct KinematicBicycle {
  VehicleParameters vehicle;
  double max_steering_angle = 1.0471975511965976;  // pi / 3
  double accel_time_constant = 0.2;
  double steering_angle_time_constant = 0.05;

  EgoSimState propagate(const EgoSimState& state, const Command& command, double dt) const;
};

// The heading in [-pi, pi), as nuPlan's principal_value.
double principal_value(double angle);

}  // namespace gw::sim
