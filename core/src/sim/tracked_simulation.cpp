#include "gw/sim/tracked_simulation.hpp"

#include "gw/sim/kinematic_bicycle.hpp"

namespace gw::sim {

EgoTrajectory simulate_tracked(const EgoTrajectory& reference, const EgoSimState& initial,
                               const VehicleParameters& vehicle, double dt) {
  LqrTracker::Params params;
  params.dt = dt;
  LqrTracker tracker(vehicle, params);
  tracker.set_reference(reference);
  const KinematicBicycle model{vehicle};
  EgoTrajectory out(reference.size());
  out[0] = initial;
  for (std::size_t t = 1; t < reference.size(); ++t)
    out[t] = model.propagate(out[t - 1], tracker.command(t - 1, out[t - 1]), dt);
  return out;
}

}  // namespace gw::sim
