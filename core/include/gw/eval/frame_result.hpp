#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gw/debug/frame_planner.hpp"
#include "gw/eval/driving_scores.hpp"
#include "gw/metrics/planning_metrics.hpp"
#include "gw/scene.hpp"

namespace gw::eval {

// A scored frame at the whole-second horizons 1..6 s: the frame's running means up to the horizon
// (metrics::l2_up_to, collision_up_to as a fraction of steps); NaN past the end of the plan.
struct HorizonScores {
  std::array<double, 6> l2{}, collision{};
  // collision split by what was hit: moving road users, static objects (a step can be both).
  std::array<double, 6> collision_moving{}, collision_static{};
};

// One scene frame of one evaluated method or grid point: what a row of the aggregate table is
// computed from (summarise), and a line of `eval --per-frame`.
struct FrameResult {
  std::string method;    // the table row's name ("GraphWorld", "tau=5 K=4", "constant velocity")
  std::string settings;  // debug::describe_settings of the run; "" for the baselines
  std::string scene;     // the scene's name
  std::size_t frame = 0;
  double timestamp = 0;
  // Empty where the frame is not scored: an incomplete ground-truth future, no recorded plan.
  std::optional<HorizonScores> scores;
  // The first counted collision of the chosen plan: the partner and the step (-1: none).
  std::int64_t partner_id = -1;
  AgentClass partner_class = AgentClass::Other;
  int partner_step = -1;
  // What the partner was to ECIG at that frame (Absent: it entered later); nullopt for a
  // baseline or a planner that does not report its neighbours.
  std::optional<debug::AgentFrameRole> partner_role;
  int chosen_mode = -1;  // -1: a baseline without modes
  double confidence = std::numeric_limits<double>::quiet_NaN();
  double replan_ms = std::numeric_limits<double>::quiet_NaN();
  // --score navsim: NAVSIM's sub-scores of the plan (empty where the frame is not scored).
  std::optional<DrivingScores> driving;
  // The tracked plan, kept until the scene's next frame has its extended comfort (not written).
  std::shared_ptr<const sim::EgoTrajectory> tracked;
};

// The per-horizon scores of a frame's metrics, for a scene sampled every `period` seconds.
HorizonScores horizon_scores(const metrics::FramePlanMetrics& m, double period);

// The chosen plan's collision partner into `r` (metrics::explain_collisions).
void note_partner(FrameResult& r, const Scene& scene, std::size_t frame,
                  const std::vector<Point2>& plan);
// What that partner was to the plan's ECIG (r.partner_role), from the plan's trace.
void note_partner_role(FrameResult& r, const Frame& f, const model::Trace& trace,
                       const model::InferenceSettings& settings);

}  // namespace gw::eval
