#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gw/closedloop/simulation.hpp"
#include "gw/map/road_map.hpp"
#include "gw/scene.hpp"

namespace gw::closedloop {

// nuPlan's closed-loop metrics (nuplan/planning/metrics/evaluation_metrics/common/*.py, with the
// thresholds of simulation_metric/high_level/*.yaml), and the log divergence beside them.
enum class ClMetric {
  NoAtFaultCollisions,  // multiplier: 0 with a vehicle or VRU, 0.5 with one object
  DrivableArea,         // multiplier: a corner farther than 0.3 m off the drivable area
  DrivingDirection,     // multiplier: 1, 0.5 or 0 by the worst 1 s of progress against a lane
  MakingProgress,       // multiplier: progress ratio at least 0.2
  Progress,             // weight 5: progress along the expert's route over the expert's
  Ttc,                  // weight 5: time to collision never under 0.95 s
  SpeedLimit,           // weight 4: over-speeding integral against 2.23 m/s for the run
  Comfort,              // weight 2: nuPlan's comfort bounds over the run
};
inline constexpr int kClMetrics = 8;
std::string_view column_name(ClMetric m);  // "nc", "dac", "ddc", "making_progress", ...
std::string_view long_name(ClMetric m);    // "no at-fault collision", ...

struct ClMetricValue {
  std::optional<double> value;  // empty: the scene cannot say ("n/a: ..." in `why`)
  std::string why;              // below 1 (or n/a): the reason in words
  int step = -1;                // where it happened (-1: the run as a whole)
};

// Something that went wrong at one step, for the timeline.
struct Infraction {
  int step = 0;
  ClMetric metric = ClMetric::NoAtFaultCollisions;
  std::string what;
};

struct ClosedLoopScore {
  std::array<ClMetricValue, kClMetrics> metrics;
  std::optional<double> cls;  // nuPlan's closed-loop score; empty when no weighted metric applies
  std::vector<double> divergence;  // per step: the ego's distance from the logged ego (rear axle)
  double divergence_mean = 0, divergence_max = 0;
  double progress_m = 0, expert_progress_m = 0;
  double min_ttc = 0;  // infinity when nothing came near
  std::vector<Infraction> infractions;

  const ClMetricValue& operator[](ClMetric m) const { return metrics[static_cast<int>(m)]; }
};

ClosedLoopScore score_run(const Scene& scene, const map::RoadMap& map, const ClosedLoopRun& run);

}  // namespace gw::closedloop
