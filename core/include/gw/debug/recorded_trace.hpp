#pragma once

#include <cstddef>

#include "gw/debug/plan_backend.hpp"
#include "gw/model/model_inputs.hpp"
#include "gw/model/trace.hpp"
#include "gw/scene.hpp"

namespace gw::debug {

// A frame's recorded outputs (recorded.* tensors, docs/scene-format.md) as a trace the views
// take, so every panel shows a user's recording as it shows a replan, without a model:
//   recorded.plan (+ plan_confidence)           -> decoded.plan_traj, plan_prob, chosen_mode
//   recorded.neighbours, or the agents with attention -> selection (distances from the scene)
//   recorded.attention_heads, or recorded.attention -> ecig_attn (one "head": the mean)
//   recorded.alpha, recorded.motions (+ motion_confidence) -> decoded.alpha, motion_traj/prob
//   recorded.world_state                         -> w_steps, w_cur, row_mask
// Trajectories are turned into the frame's ego coordinates. What was not recorded stays empty.
// Returns false (trace untouched) when the frame has no recorded.plan. `inputs` gets the frame's
// agent rows (ids, classes, positions) in the demo architecture's layout.
bool recorded_trace(const Scene& scene, std::size_t frame, model::ModelInputs& inputs,
                    model::Trace& trace);

// The recording as a plan backend (the per-frame series over a recorded scene): a frame without
// recorded.plan gives an empty trace (no plan rows). The settings are ignored.
class RecordedBackend : public PlanBackend {
 public:
  void plan(const Scene& scene, std::size_t frame, const model::InferenceSettings&) override {
    if (!recorded_trace(scene, frame, inputs_, trace_)) trace_ = model::Trace{};
  }
  const model::Trace& trace() const override { return trace_; }
  double replan_ms() const override { return 0; }
  int horizon() const override { return static_cast<int>(trace_.decoded.plan_traj.cols() / 2); }
  std::string name() const override { return "recorded"; }

 private:
  model::ModelInputs inputs_;
  model::Trace trace_;
};

}  // namespace gw::debug
