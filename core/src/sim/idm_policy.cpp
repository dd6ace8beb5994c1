#include "gw/sim/idm_policy.hpp"

#include <algorithm>
#include <cmath>

namespace gw::sim {

double idm_acceleration(const IdmParameters& p, double velocity, double gap, double lead_velocity) {
  const double s_star =
      p.min_gap + velocity * p.headway +
      velocity * (velocity - lead_velocity) / (2 * std::sqrt(p.accel_max * p.decel_max));
  const double s_alpha = std::max(gap, p.min_gap);
  const double accel = p.accel_max * (1 - std::pow(velocity / p.target_velocity, p.exponent) -
                                      (s_star / s_alpha) * (s_star / s_alpha));
  return std::clamp(accel, -p.decel_max, p.accel_max);
}

}  // namespace gw::sim
