#pragma once

#include <vector>

#include "gw/map/road_map.hpp"
#include "gw/scene.hpp"
#include "gw/sim/ego_state.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::score {

// NAVSIM's PDM-Closed (abstract_pdm_closed_planner.py, pdm_generator.py, batch_idm_policy.py,
// pdm_closed_planner.yaml): IDM along three paths (the route's centerline from the starting lane
// and parallels 1 m either side) at 0.2, 0.4, 0.6, 0.8 and 1.0 of the starting lane's speed
// limit (15 m/s where unknown), each proposal tracked by the LQR on the bicycle model and scored
// on a constant-velocity forecast; the best proposal is kept. NAVSIM v1.1's and v2's own scorers
// can keep different proposals: both are reported.
struct PdmClosed {
  bool available = false;  // false without a route (no starting lane, no centerline)
  map::Path centerline;
  int starting_lane = -1;                     // RoadMap lane index
  double target_speed_limit = 0;              // m/s, what the fractions multiply
  std::vector<sim::EgoTrajectory> proposals;  // the IDM references, kScorePoses + 1 states
  std::vector<sim::EgoTrajectory> simulated;  // tracked from the logged ego
  std::vector<double> scores_v1, scores_v2;   // the planner's own scores
  int chosen_v1 = 0, chosen_v2 = 0;
};

PdmClosed run_pdm_closed(const Scene& scene, std::size_t frame, const map::RoadMap& map,
                         const sim::EgoSimState& ego, const sim::VehicleParameters& vehicle);

}  // namespace gw::score
