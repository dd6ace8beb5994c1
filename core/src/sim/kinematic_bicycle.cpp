#include "gw/sim/kinematic_bicycle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gw::sim {

double principal_value(double angle) {
  const double two_pi = 2 * std::numbers::pi;
  double r = std::fmod(angle + std::numbers::pi, two_pi);
  if (r < 0) r += two_pi;
  return r - std::numbers::pi;
}

EgoSimState KinematicBicycle::propagate(const EgoSimState& s, const Command& c, double dt) const {
  // The commands through a first-order lag.
  const double ideal_steering = dt * c.steering_rate + s.steering_angle;
  const double accel = dt / (dt + accel_time_constant) * (c.acceleration - s.ax) + s.ax;
  const double steering =
      dt / (dt + steering_angle_time_constant) * (ideal_steering - s.steering_angle) +
      s.steering_angle;
  const double steering_rate = (steering - s.steering_angle) / dt;

  // Derivatives of the propagating state (its pose, speed and steering angle are the old ones).
  const double x_dot = s.vx * std::cos(s.heading), y_dot = s.vx * std::sin(s.heading);
  const double heading_dot = s.vx * std::tan(s.steering_angle) / vehicle.wheel_base;

  EgoSimState o = s;
  o.x = s.x + x_dot * dt;
  o.y = s.y + y_dot * dt;
  o.heading = principal_value(s.heading + heading_dot * dt);
  o.vx = s.vx + accel * dt;
  o.vy = 0.0;
  o.steering_angle =
      std::clamp(s.steering_angle + steering_rate * dt, -max_steering_angle, max_steering_angle);
  o.angular_velocity = o.vx * std::tan(o.steering_angle) / vehicle.wheel_base;
  o.ax = accel;
  o.ay = 0.0;
  o.angular_acceleration = (o.angular_velocity - s.angular_velocity) / dt;
  o.steering_rate = steering_rate;
  return o;
}

}  // namespace gw::sim
