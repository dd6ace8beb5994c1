#pragma once

namespace gw::sim {

// The intelligent driver model as nuPlan's IDMPolicy (nuplan/planning/simulation/observation/idm/
// idm_policy.py) and NAVSIM's BatchIDMPolicy compute it: the acceleration towards
// `target_velocity`, held back by a leader `gap` metres ahead (bumper to bumper, at least
// min_gap) closing at `velocity - lead_velocity`, clipped to [-decel_max, accel_max].
struct IdmParameters {
  double target_velocity = 10.0;  // m/s
  double min_gap = 1.0;           // m
  double headway = 1.5;           // s
  double accel_max = 1.0;         // m/s²
  double decel_max = 2.0;         // m/s², positive
  double exponent = 4.0;          // the free-road exponent (delta)

  // nuPlan's reactive agents (idm_agents_observation.yaml).
  static IdmParameters nuplan_agents() { return {}; }
};

double idm_acceleration(const IdmParameters& p, double velocity, double gap, double lead_velocity);

}  // namespace gw::sim
