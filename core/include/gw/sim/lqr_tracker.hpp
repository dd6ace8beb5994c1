#pragma once

#include <vector>

#include "gw/sim/ego_state.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::sim {

// NAVSIM's LQR tracker (navsim/planning/simulation/planner/pdm_planner/simulation/batch_lqr.py and
// batch_lqr_utils.py, itself from nuPlan's LQRTracker) for one reference trajectory. The reference
// is fitted once with regularised least squares to a velocity and a curvature profile; each step
// then solves a one-step longitudinal LQR (velocity at the end of the horizon) and a lateral one
// (lateral error, heading error and steering angle after `horizon` Euler steps of the linearised
// bicycle), or a proportional stopping controller when both the reference and the ego are slow.
class LqrTracker {
 public:
  // NAVSIM's defaults (BatchLQRTracker.__init__; PDMSimulator sets discretization_time to the
  // proposal interval, 0.1 s).
  struct Params {
    double q_longitudinal = 10.0, r_longitudinal = 1.0;
    double q_lateral[3] = {1.0, 10.0, 0.0};  // lateral error, heading error, steering angle
    double r_lateral = 1.0;
    double dt = 0.1;
    int horizon = 10;
    double jerk_penalty = 1e-4, curvature_rate_penalty = 1e-2;
    double stopping_gain = 0.5, stopping_velocity = 0.2;
  };

  explicit LqrTracker(const VehicleParameters& vehicle, Params params);
  explicit LqrTracker(const VehicleParameters& vehicle) : LqrTracker(vehicle, Params{}) {}

  // The reference: poses at `dt` intervals, the first at the current time (at least 3).
  void set_reference(const EgoTrajectory& reference);
  // The command at step `index` of the reference from the ego's `current` state.
  Command command(std::size_t index, const EgoSimState& current) const;

  // The fitted profiles, one value per reference displacement (for tests).
  const std::vector<double>& velocity_profile() const { return velocity_; }
  const std::vector<double>& curvature_profile() const { return curvature_; }

 private:
  VehicleParameters vehicle_;
  Params p_;
  EgoTrajectory reference_;
  std::vector<double> velocity_, curvature_;
};

}  // namespace gw::sim
