#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gw/map/road_map.hpp"
#include "gw/score/comfort.hpp"
#include "gw/score/observation.hpp"
#include "gw/sim/ego_state.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::score {

// nuPlan's collision types (nuplan/planning/metrics/utils/collision_utils.py), as NAVSIM's
// get_collision_type assigns them (pdm_scorer_utils.py).
enum class CollisionType { StoppedEgo, StoppedTrack, ActiveFront, ActiveRear, ActiveLateral };
std::string_view to_string(CollisionType t);

// What one frame's scoring reads besides the simulated trajectories.
struct ScoreContext {
  const map::RoadMap* map = nullptr;
  const Observation* observation = nullptr;
  map::Path centerline;  // PDM-Closed's centerline (progress, lane keeping); empty without a route
  sim::VehicleParameters vehicle;
  sim::EgoTrajectory history;  // the logged ego's states before now at 0.1 s (history comfort)
  // PDM-Closed's own scorer has no past trajectory: NAVSIM then counts every proposal as
  // comfortable in history (HC = 1) without looking.
  bool check_history_comfort = true;
};

struct CollisionEvent {
  int step = 0;
  int track = 0;  // into Observation::tracks
  CollisionType type = CollisionType::ActiveFront;
};
struct OffRoadEvent {
  int step = 0;
  int corner = 0;  // BBCoordsIndex: 0 front left, 1 rear left, 2 rear right, 3 front right
  double outside_m = 0;
};
struct OncomingEvent {
  int step = 0;  // where the 1 s window of oncoming progress peaks
  double metres = 0;
};
struct RedLightEvent {
  int step = 0;
  std::int64_t lane_id = 0;
};
struct TtcEvent {
  int step = 0;
  int track = 0;
  double look_ahead_s = 0;  // how far the ego was projected (0, 0.3, 0.6 or 0.9 s)
  bool ahead = true;        // within 30° of the ego's heading (else: not behind, off-lane)
};
struct LaneKeepingEvent {
  int step = 0;  // where the 2 s run that failed began
  double max_deviation_m = 0;
};

// NAVSIM's per-proposal metrics before the progress normalisation (PDMScorer.score_proposals,
// pdm_scorer.py, v1.1 and v2), with what made each fail. Every v2 sub-score is computed the same
// way for v1.1, except time to collision (v1.1 looks from every step, v2 only from the steps
// whose 0.9 s look-ahead stays inside the 4 s) and comfort (v1.1's "C" and v2's history comfort).
// A value is nullopt where the scene cannot say (no drivable area, no route).
struct ProposalMetrics {
  double nc = 1;
  std::optional<CollisionEvent> collision;
  std::optional<double> dac;
  std::optional<OffRoadEvent> off_road;
  std::optional<double> ddc;
  std::optional<OncomingEvent> oncoming;
  std::optional<double> tlc;
  std::optional<RedLightEvent> red_light;
  std::optional<double> progress_m;  // along the centerline, clipped at 0
  double ttc = 1, ttc_v1 = 1;
  std::optional<TtcEvent>
      ttc_event;  // the first infraction (v1.1's loop; v2 counts it up to 3.1 s)
  std::optional<double> lk;
  std::optional<LaneKeepingEvent> lane_keeping;
  double comfort = 1;  // v1.1 "C"
  ComfortResult comfort_result;
  double history_comfort = 1;  // v2 "HC"
  ComfortResult history_comfort_result;

  // Per step: the box leaves the drivable area, the centre is off the route's lanes (oncoming),
  // the box spans lanes.
  std::vector<char> off_road_steps, oncoming_steps, multiple_lanes_steps;

  double multiplicative_v1() const;  // NC · DAC
  double multiplicative_v2() const;  // NC · DAC · DDC · TLC
};

// Scores proposals simulated over kScorePoses steps (each kScorePoses + 1 states).
std::vector<ProposalMetrics> measure_proposals(const std::vector<sim::EgoTrajectory>& proposals,
                                               const ScoreContext& context);

// NAVSIM's progress normalisation (_aggregate_scores): raw progress times the multiplicative
// metrics, over the best of the proposals when that exceeds `threshold` metres, else 1 (0 where
// a multiplicative metric is 0). nullopt for all when progress is unknown.
std::vector<std::optional<double>> normalised_progress(const std::vector<ProposalMetrics>& metrics,
                                                       bool v2, double threshold);

}  // namespace gw::score
