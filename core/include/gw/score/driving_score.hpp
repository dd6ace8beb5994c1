#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gw/map/road_map.hpp"
#include "gw/scene.hpp"
#include "gw/score/observation.hpp"
#include "gw/score/pdm_closed.hpp"
#include "gw/score/pdm_scorer.hpp"
#include "gw/sim/ego_state.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::score {

// NAVSIM's sub-scores: multiplicative no at-fault collision, drivable area, driving direction and
// traffic lights; weighted ego progress, time to collision, lane keeping, comfort (v1.1), history
// comfort and extended comfort (v2).
enum class SubScore { NC, DAC, DDC, TLC, EP, TTC, LK, C, HC, EC };
inline constexpr int kSubScores = 10;
std::string_view column_name(SubScore s);  // "nc", "dac", ...
std::string_view long_name(SubScore s);    // "no at-fault collision", ...

// One sub-score of one plan. `value` is nullopt where the scene cannot say (`why` says why,
// "n/a: ..."); below 1, `why` gives the reason in words and `step` where it happens (0.1 s
// steps from now). `human_filtered`: the logged human fails it too, so NAVSIM v2 counts 1.
struct SubScoreValue {
  std::optional<double> value;
  std::optional<double> raw;  // before the human filter
  std::string why;
  int step = -1;
  bool human_filtered = false;
};

struct PlanScore {
  std::array<SubScoreValue, kSubScores> sub;
  // v1.1's progress and time to collision, which PDMS uses (sub[] holds v2's).
  std::optional<double> ep_v1;
  double ttc_v1 = 1;
  std::optional<double> pdms, epdms;  // over the sub-scores the scene can say
  std::optional<double> progress_m, pdm_closed_progress_m;
  sim::EgoTrajectory reference;  // what the tracker followed: 0.1 s, 4 s
  sim::EgoTrajectory simulated;  // the tracked plan
  ProposalMetrics metrics;

  const SubScoreValue& operator[](SubScore s) const { return sub[static_cast<int>(s)]; }
};

// The weights (pdm_scorer.py, the v1.1 and v2 scoring configs).
inline constexpr double kWeightEp = 5, kWeightTtc = 5, kWeightC = 2, kWeightLk = 2, kWeightHc = 2,
                        kWeightEc = 2;

// Whether frame `frame` can be scored: NAVSIM scores 4 s, and the human filter, the log's agents
// and the logged ego need the log that far. Every row scores the same frames.
bool scores_frame(const Scene& scene, std::size_t frame);

// Everything about one frame that does not depend on the plan: the log's observation, the
// logged ego and its history, PDM-Closed, and the human's own score for NAVSIM v2's filter.
// Built once per frame; score() is then cheap.
class FrameScorer {
 public:
  FrameScorer(const Scene& scene, std::size_t frame, const map::RoadMap& map);

  // Scores a plan in ego coordinates (pose k is (k + 1) periods ahead). `previous` is the same
  // planner's tracked plan at the frame before (extended comfort; nullptr: n/a), `interval` the
  // seconds between the two frames.
  PlanScore score(const std::vector<Pose>& plan, const sim::EgoTrajectory* previous = nullptr,
                  double interval = 0) const;

  const PdmClosed& pdm_closed() const { return pdm_; }
  // PDM-Closed's own proposal (v2's choice) scored like any plan.
  PlanScore score_pdm_closed(const sim::EgoTrajectory* previous = nullptr,
                             double interval = 0) const;
  const PlanScore& human() const { return human_; }
  const Observation& observation() const { return observation_; }
  const sim::VehicleParameters& vehicle() const { return vehicle_; }
  const sim::EgoSimState& initial() const { return initial_; }

 private:
  PlanScore score_reference(sim::EgoTrajectory reference, const sim::EgoTrajectory* previous,
                            double interval, bool filter) const;

  const Scene& scene_;
  std::size_t frame_;
  const map::RoadMap& map_;
  sim::VehicleParameters vehicle_;
  sim::EgoSimState initial_;
  Observation observation_;
  ScoreContext context_;
  PdmClosed pdm_;
  std::vector<ProposalMetrics> pdm_chosen_metrics_;  // v1's choice, then v2's when it differs
  PlanScore human_;
  // The human scored alone, as the filter sees it (its progress is not relative to PDM-Closed).
  std::array<SubScoreValue, kSubScores> human_alone_;
};

}  // namespace gw::score
