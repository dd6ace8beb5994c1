// The PyTorch reference served as an external planner (python -m graphworld.serve) against the
// C++ head with the same demo weights: every returned tensor within 1e-5 of the head's trace
// (relative to the tensor's largest magnitude, at least 1), over frames and settings.

#include <gtest/gtest.h>

#include "../support/test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gw/debug/frame_planner.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/planner/external_planner.hpp"
#include "gw/scene_io.hpp"
#include "planner_commands.hpp"

namespace gw {

namespace {

constexpr double kTolerance = 1e-5;

double worst = 0;  // over every comparison, printed at the end

double relative_error(const nn::Mat& a, const nn::Mat& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || b.size() == 0) return INFINITY;
  const double scale = std::max(1.0, static_cast<double>(b.cwiseAbs().maxCoeff()));
  const double e = static_cast<double>((a - b).cwiseAbs().maxCoeff()) / scale;
  worst = std::max(worst, e);
  return e;
}

struct Case {
  const char* scene;
  std::size_t frame;
  model::InferenceSettings settings;
};

std::vector<Case> cases() {
  model::InferenceSettings wide;
  wide.K = 4;
  wide.tau = 25;
  wide.S = 4;
  wide.solver = model::Solver::Heun;
  model::InferenceSettings nearest_full;
  nearest_full.strategy = model::NeighbourStrategy::Nearest;
  nearest_full.graph = model::GraphStructure::Full;
  nearest_full.K = 16;
  model::InferenceSettings excluding;
  excluding.excluded = {1, 2};
  excluding.ignore_static = true;
  return {{"highway_cut_in", 20, {}},
          {"urban_stop_and_go", 31, wide},
          {"pedestrian_crossing", 15, nearest_full},
          {"unprotected_left_turn", 25, excluding},
          {"highway_merge", 5, {}}};
}

TEST(ReferencePlanner, MatchesTheCppHeadTo1e5) {
  GW_SKIP_IN_SANITIZER_TREE();  // PyTorch's work; the C++ side's parity: cpp_matches_reference_*
  const std::string weights = test::source_dir() + "/assets/models/graphworld-demo.safetensors";
  planner::ExternalPlanner external(test::reference_planner(weights));
  EXPECT_NE(external.name().find("graphworld-reference"), std::string::npos);
  debug::FramePlanner head(model::ModelWeights::load(weights));
  for (Case c : cases()) {
    const Scene scene =
        load_scene(test::source_dir() + "/scenes/builtin/" + c.scene + ".gwscene.json");
    if (c.settings.ignore_static || !c.settings.excluded.empty()) {
      // Exclude two real agents of this frame.
      c.settings.excluded = {scene.frames[c.frame].agents.at(0).id};
    }
    head.plan(scene, c.frame, c.settings);
    external.plan(scene, c.frame, c.settings);
    const model::Trace& a = external.trace();
    const model::Trace& b = head.trace();
    SCOPED_TRACE(std::string(c.scene) + " frame " + std::to_string(c.frame));
    EXPECT_LE(relative_error(a.decoded.plan_traj, b.decoded.plan_traj), kTolerance);
    EXPECT_LE(relative_error(a.decoded.plan_prob, b.decoded.plan_prob), kTolerance);
    EXPECT_EQ(a.decoded.chosen_mode, b.decoded.chosen_mode);
    EXPECT_LE(relative_error(a.decoded.alpha, b.decoded.alpha), kTolerance);
    EXPECT_LE(relative_error(a.decoded.motion_traj, b.decoded.motion_traj), kTolerance);
    EXPECT_LE(relative_error(a.decoded.motion_prob, b.decoded.motion_prob), kTolerance);
    EXPECT_EQ(a.selection.index, b.selection.index);
    EXPECT_LE(relative_error(a.ecig_attn, b.ecig_attn), kTolerance);
    ASSERT_EQ(a.w_steps.size(), b.w_steps.size());
    for (std::size_t k = 0; k < a.w_steps.size(); ++k)
      EXPECT_LE(relative_error(a.w_steps[k], b.w_steps[k]), kTolerance) << "w_steps " << k;
  }
  std::printf("largest relative difference over %zu cases: %.3g\n", cases().size(), worst);
}

// A minimum detection score reaches the planner with the agents' scores (inputs.agent_score), and
// both leave the same weak detections out of ECIG.
TEST(ReferencePlanner, MinScoreLeavesTheSameDetectionsOut) {
  GW_SKIP_IN_SANITIZER_TREE();  // PyTorch's work; the C++ side's parity: cpp_matches_reference_*
  const std::string weights = test::source_dir() + "/assets/models/graphworld-demo.safetensors";
  planner::ExternalPlanner external(test::reference_planner(weights));
  debug::FramePlanner head(model::ModelWeights::load(weights));
  Scene scene = load_scene(test::source_dir() + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  const std::size_t frame = 31;
  auto& agents = scene.frames[frame].agents;
  ASSERT_GE(agents.size(), 4u);
  for (std::size_t i = 0; i < agents.size(); ++i) agents[i].score = i % 2 ? 0.9 : 0.2;
  model::InferenceSettings s;
  s.tau = 40;
  s.min_score = 0.5f;
  head.plan(scene, frame, s);
  external.plan(scene, frame, s);
  const model::Trace& a = external.trace();
  const model::Trace& b = head.trace();
  EXPECT_EQ(a.selection.index, b.selection.index);
  for (const int row : b.selection.index) {
    if (row < 0) continue;
    EXPECT_EQ(row % 2, 1) << "row " << row << " scores 0.2";
  }
  EXPECT_LE(relative_error(a.decoded.plan_traj, b.decoded.plan_traj), kTolerance);
  EXPECT_LE(relative_error(a.decoded.alpha, b.decoded.alpha), kTolerance);
}

// The flow-time slider through the planner: at t = 0.3 and 0.7 the reference answers with the
// plan decoded from W(t), and it equals the C++ head's probe at the same t.
TEST(ReferencePlanner, FlowTimeProbeMatchesTheCppHead) {
  GW_SKIP_IN_SANITIZER_TREE();  // PyTorch's work; the C++ side's parity: cpp_matches_reference_*
  const std::string weights = test::source_dir() + "/assets/models/graphworld-demo.safetensors";
  planner::ExternalPlanner external(test::reference_planner(weights));
  EXPECT_TRUE(external.info().settings.count("flow_t"));
  debug::FramePlanner head(model::ModelWeights::load(weights));
  const Scene scene =
      load_scene(test::source_dir() + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  const model::InferenceSettings s;
  head.plan(scene, 31, s);
  const nn::Mat final_plan = head.trace().decoded.plan_traj;
  for (float t : {0.3f, 0.7f}) {
    SCOPED_TRACE("flow t " + std::to_string(t));
    nn::Mat w_t;
    model::Decoded probed;
    head.probe(t, w_t, probed);
    external.plan_at(scene, 31, s, t);
    const model::Decoded& a = external.trace().decoded;
    EXPECT_LE(relative_error(a.plan_traj, probed.plan_traj), kTolerance);
    EXPECT_LE(relative_error(a.plan_prob, probed.plan_prob), kTolerance);
    EXPECT_LE(relative_error(a.alpha, probed.alpha), kTolerance);
    EXPECT_GT((probed.plan_traj - final_plan).cwiseAbs().maxCoeff(), 1e-3)
        << "the probe at t < 1 should not be the final plan";
  }
}

}  // namespace

}  // namespace gw
