#pragma once

#include "gw/sim/ego_state.hpp"
#include "gw/sim/lqr_tracker.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::sim {

// NAVSIM's PDMSimulator.simulate_proposals for one trajectory: the LQR tracker follows
// `reference` (poses every `dt` from now, reference[0] now) and the bicycle model moves the ego
// from `initial`; the result has one state per reference state, the first `initial`.
EgoTrajectory simulate_tracked(const EgoTrajectory& reference, const EgoSimState& initial,
                               const VehicleParameters& vehicle, double dt = 0.1);

}  // namespace gw::sim
