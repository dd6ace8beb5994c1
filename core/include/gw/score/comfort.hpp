#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "gw/sim/ego_state.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::score {

// NAVSIM's comfort metrics (navsim/planning/simulation/planner/pdm_planner/scoring/
// pdm_comfort_metrics.py) on states sampled every `dt` seconds.
//
// V1 is NAVSIM v1.1's ego_is_comfortable (the "C" of PDMS): longitudinal and lateral
// acceleration smoothed by one quadratic over the whole horizon, jerks from accelerations
// smoothed over 8 samples then differentiated over the whole horizon. V2 is NAVSIM v2's (history
// comfort, HC): accelerations at the box centre (nuPlan's rigid-body shift from the rear axle),
// smoothed over 8 samples, jerks differentiated over 15. Both: yaw rate and yaw acceleration from
// the unwrapped heading over 5 samples (the window argument never reaches the filter).
enum class ComfortVersion { V1, V2 };

enum class ComfortQuantity { LonAccel, LatAccel, Jerk, LonJerk, YawAccel, YawRate };
inline constexpr int kComfortQuantities = 6;
std::string_view to_string(ComfortQuantity q);  // "longitudinal acceleration", ...
std::string_view unit_of(ComfortQuantity q);    // "m/s²", ...

// NAVSIM's bounds (pdm_comfort_metrics.py), strict: a value must lie inside (min, max).
struct ComfortBound {
  double min, max;
};
ComfortBound bound_of(ComfortQuantity q);

// Each quantity's filtered series (rounded to 8 decimals as NAVSIM does), one value per state.
struct ComfortSeries {
  std::array<std::vector<double>, kComfortQuantities> values;
  const std::vector<double>& operator[](ComfortQuantity q) const {
    return values[static_cast<int>(q)];
  }
};
ComfortSeries comfort_series(const sim::EgoTrajectory& states, double dt, ComfortVersion version,
                             const sim::VehicleParameters& vehicle);

// The first quantity (in NAVSIM's order) outside its bound, and where it is furthest outside.
struct ComfortViolation {
  ComfortQuantity quantity = ComfortQuantity::LonAccel;
  std::size_t index = 0;  // into the states
  double value = 0, bound = 0;
};
struct ComfortResult {
  bool comfortable = true;
  std::vector<ComfortViolation> violations;  // every quantity outside, in NAVSIM's order
};
ComfortResult check_comfort(const ComfortSeries& series);

// NAVSIM v2's two-frame extended comfort (ego_is_two_frame_extended_comfort and
// SceneAggregator._compute_two_frame_comfort): the current frame's simulated states and the
// previous frame's, `offset` samples later (the frames' interval over dt), over their overlap;
// RMS differences of acceleration magnitude, jerk, yaw rate and yaw acceleration within 0.7 m/s²,
// 0.5 m/s³, 0.1 rad/s, 0.1 rad/s².
struct ExtendedComfort {
  bool comfortable = true;
  double rms_acceleration = 0, rms_jerk = 0, rms_yaw_rate = 0, rms_yaw_accel = 0;
};
inline constexpr double kEcAcceleration = 0.7, kEcJerk = 0.5, kEcYawRate = 0.1, kEcYawAccel = 0.1;
ExtendedComfort extended_comfort(const sim::EgoTrajectory& current,
                                 const sim::EgoTrajectory& previous, int offset, double dt);

}  // namespace gw::score
