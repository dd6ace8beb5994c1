#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gw/debug/agent_roles.hpp"
#include "gw/debug/plan_backend.hpp"
#include "gw/metrics/collision_explanation.hpp"
#include "gw/metrics/planning_metrics.hpp"
#include "gw/model/encoders.hpp"
#include "gw/model/graphworld_head.hpp"
#include "gw/scene.hpp"

namespace gw::debug {

// One replan of one scene frame with its inputs kept, so that the flow-time probe and the views
// can use them. Recorded tensors are used when the frame has them, the state encoders otherwise.
class FramePlanner : public PlanBackend {
 public:
  explicit FramePlanner(std::shared_ptr<const model::ModelWeights> weights);
  void plan(const Scene& scene, std::size_t frame, const model::InferenceSettings& s) override;
  void probe(float t, nn::Mat& w_t, model::Decoded& out);

  const model::ModelInputs& inputs() const { return inputs_; }
  const model::EncodedFrame& encoded() const { return encoded_; }
  const model::Trace& trace() const override { return trace_; }
  double replan_ms() const override { return trace_.times.total_ms(); }
  int horizon() const override { return head_.weights().config.arch.T; }
  std::string name() const override { return "GraphWorld (C++ head)"; }
  const model::ModelWeights& weights() const { return head_.weights(); }

 private:
  model::Encoders encoders_;
  model::GraphWorldHead head_;
  model::ModelInputs inputs_;
  model::EncodedFrame encoded_;
  model::Trace trace_;
};

// "" when every plan, confidence and agent motion of `d` is finite; otherwise which tensor and
// element is not ("plan_traj[2, 5] is NaN"). Overflowing weights or inputs give such plans, and a
// metric of them would be meaningless: callers report it as an error.
std::string non_finite_output(const model::Decoded& d);
// The chosen ego plan of a decoded world state as points in ego coordinates.
std::vector<Point2> plan_points(const model::Decoded& d, int mode);

// Per-frame figures for the metric curves and the failure finder.
struct FrameStats {
  std::optional<metrics::FramePlanMetrics> plan;  // empty when the ground truth is incomplete
  double attention_entropy = 0;  // mean over ego queries of the head-mean attention's entropy,
                                 // divided by log(keys): 0 = one neighbour, 1 = uniform
  double alpha_collapse = 0;     // 1 - mean over selected neighbours of (max - min) alpha
  int selected = 0;
  // The largest attention (mean over heads and ego queries) any static agent (barrier, cone,
  // other) received, and which one (-1: none was a neighbour): clutter taking the model's focus.
  double static_attention = 0;
  std::int64_t static_attention_agent = -1;
  // The nearest agent the chosen plan collides with (counted) that was not a neighbour: its
  // distance to the ego now (-1: none), and its id. The model planned into what it did not see.
  double unseen_collision_m = -1;
  std::int64_t unseen_collision_agent = -1;
  // One line on why the plan failed, when it collides: the partner, when, whether the model saw it
  // and where it predicted the partner against where it went, e.g. "collides with car #3 at
  // 2.0 s (0.9 m deep); #3 was outside tau; predicted to move 12.0 m by then, moved 3.1 m".
  std::string explanation;
  // The chosen plan in ego coordinates (the next frame's driving score compares with it).
  std::vector<Point2> chosen_plan;
  // NAVSIM's driving score of the chosen plan (docs/driving-score.md), with extended comfort
  // against the previous frame's; empty where the frame cannot be scored. `score_reason`: the
  // first sub-score below 1 and why.
  std::optional<double> pdms, epdms;
  std::string score_reason;
  // For the agent timeline. The agent row in each K slot (-1: padding or the ego), the attention
  // each slot received (mean over heads and ego queries; empty when the source gave none), the
  // rows within tau that K trimmed (known only when the slots come from the rules: see
  // NeighbourSelection::from_rules), and alpha [N, M] (empty when not given).
  std::vector<int> slot_rows;
  std::vector<float> slot_attention;
  std::vector<int> trimmed_rows;
  bool roles_from_rules = true;
  nn::Mat alpha;
};

// An agent's role in a frame of the agent timeline (agent_roles.hpp) from its FrameStats: `row` is
// the agent's row in that frame (-1: not in it); `settings` those the frame was planned with.
// NotNeighbour: a recording's or a planner's slots, whose rules are not known.
AgentFrameRole agent_frame_role(const FrameStats& st, const AgentState* agent, int row,
                                const model::InferenceSettings& settings);

// The explanation line above for one frame's trace, planned with `settings`, and the collisions
// of its chosen plan (metrics::explain_collisions); "" when none counts.
std::string explain_frame(const Scene& scene, std::size_t frame, const model::Trace& trace,
                          const std::vector<metrics::PlanCollision>& hits,
                          const model::InferenceSettings& settings);

FrameStats frame_stats(const Scene& scene, std::size_t frame, const model::Trace& trace, int heads,
                       const model::InferenceSettings& settings);

}  // namespace gw::debug
