#pragma once

#include <vector>

namespace gw::sim {

// One ego state as NAVSIM's state arrays hold it (pdm_enums.StateIndex): the rear axle's pose in
// the scene frame, velocity and acceleration in the vehicle frame, the steering angle and its rate,
// the yaw rate and its rate. The tracker and the bicycle model work on these.
struct EgoSimState {
  double x = 0, y = 0, heading = 0;
  double vx = 0, vy = 0;  // m/s, along and across the vehicle
  double ax = 0, ay = 0;  // m/s²
  double steering_angle = 0, steering_rate = 0;
  double angular_velocity = 0, angular_acceleration = 0;
};

using EgoTrajectory = std::vector<EgoSimState>;

// A controller's output for one step (NAVSIM's DynamicStateIndex): longitudinal acceleration and
// steering rate.
struct Command {
  double acceleration = 0, steering_rate = 0;
};

// The angle in (-pi, pi].
double normalize_angle(double a);

}  // namespace gw::sim
