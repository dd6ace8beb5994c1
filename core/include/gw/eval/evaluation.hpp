#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gw/debug/plan_backend.hpp"
#include "gw/eval/frame_result.hpp"
#include "gw/model/model_config.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/scene.hpp"

namespace gw::eval {

// One row of an evaluation table: open-loop planning metrics over a scene set, SparseDrive's
// convention (metrics::HorizonAccumulator), at the whole-second horizons 1..6 s.
struct EvalRow {
  std::string method;
  int scenes = 0, frames = 0;
  std::array<double, 6> l2{}, collision{};  // metres; percent
  double l2_avg = 0, collision_avg = 0;     // mean over the six horizons
  // The collision columns split by what was hit (metrics::FramePlanMetrics); percent.
  std::array<double, 6> collision_moving{}, collision_static{};
  double collision_moving_avg = 0, collision_static_avg = 0;
  double replan_ms = 0;  // median over frames of the head's replan (neighbour selection to decode;
                         // scene features and encoders excluded); 0 for baselines without a model
  std::optional<DrivingMeans> driving;  // --score navsim
};

// Called after each frame: frames done so far of this row, and the row's total.
using Progress = std::function<void(int done, int total)>;

// Called once per scene when all its frames are done, with their results in frame order (`scene`
// indexes the scenes evaluated); called from worker threads, one call at a time.
using SceneDone = std::function<void(std::size_t scene, const std::vector<FrameResult>& results)>;

// What an evaluation reports besides its row. `frames` receives every frame's result (eval
// --per-frame); the row is computed from them (summarise), so the table and the file agree.
struct EvalHooks {
  Progress progress;
  std::vector<FrameResult>* frames = nullptr;
  SceneDone scene_done;       // eval --resume: a finished unit is written at once
  bool score_navsim = false;  // eval --score navsim: every scored frame gets DrivingScores
};

// The table row from frames' results, in the order given: the one path from per-frame results
// to the aggregate (a run, a shard, a merge). `scenes` counts the distinct scene names; replan_ms
// is the median of the measured replan times (0 when none).
EvalRow summarise(const std::string& method, const std::vector<FrameResult>& results);

// Frames the metrics can use (a complete ground-truth future), over all scenes.
int evaluable_frames(const std::vector<Scene>& scenes, int steps);

// Where the ground-truth ego itself overlaps another agent's box: steps the collision rate leaves
// out (as SparseDrive does), a property of the scenes and the same for every row. Many such steps
// point at the data (a box offset, a mislabelled track) rather than at a planner.
struct GroundTruthOverlaps {
  int frames = 0, frames_overlapping = 0;  // frames with a complete ground-truth future
  int steps = 0, steps_overlapping = 0;
};
GroundTruthOverlaps ground_truth_overlaps(const std::vector<Scene>& scenes);

EvalRow evaluate_constant_velocity(const std::vector<Scene>& scenes, const EvalHooks& hooks = {});

// NAVSIM's PDM-Closed (score::run_pdm_closed) as a baseline: its 4 s trajectory, every period
// (the horizons past 4 s are not covered); frames without a route are left out.
EvalRow evaluate_pdm_closed(const std::vector<Scene>& scenes, const EvalHooks& hooks = {});

// The logged ego's own future as a plan: the human of NAVSIM's filter, scored like a planner.
EvalRow evaluate_human(const std::vector<Scene>& scenes, const EvalHooks& hooks = {});

// The plans recorded in the scenes (recorded.plan, the most confident mode), scored like any
// planner's; frames without a recorded plan are left out (EvalRow::frames says how many counted).
EvalRow evaluate_recorded(const std::vector<Scene>& scenes, const EvalHooks& hooks = {});

// Replans every frame with `settings`; `jobs` threads, each with its own head (replan times are
// only comparable between rows run with the same number of jobs).
EvalRow evaluate_model(const std::vector<Scene>& scenes,
                       std::shared_ptr<const model::ModelWeights> weights,
                       const model::InferenceSettings& settings, const std::string& method,
                       int jobs, const EvalHooks& hooks = {});

// Makes one backend per worker thread (an external planner: one process each).
using BackendFactory = std::function<std::unique_ptr<debug::PlanBackend>()>;

// The same with any backend; replan_ms is the median of its replan_ms(). An empty `method` names
// the row after the backend (its name()).
EvalRow evaluate_backend(const std::vector<Scene>& scenes, const BackendFactory& make,
                         const model::InferenceSettings& settings, const std::string& method,
                         int jobs, const EvalHooks& hooks = {});

}  // namespace gw::eval
