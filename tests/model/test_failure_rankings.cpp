// The failure finder's two rankings beyond collision and L2: a collision with an agent that was
// not a neighbour (the model planned into what it did not see), and attention spent on static
// clutter.

#include <gtest/gtest.h>

#include "../support/source_dir.hpp"
#include "gw/debug/frame_planner.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/scene_io.hpp"

namespace gw::debug {

namespace {

const std::string kSmall = "/tests/fixtures/head_small/weights.safetensors";

// urban_stop_and_go frame 31: the small model's plan hits parked car #56 (golden
// collision_explained); with K = 3 #56 is a neighbour, with K = 1 it is trimmed.
FrameStats stats_with_k(int K) {
  const Scene scene = load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  FramePlanner planner(model::ModelWeights::load(GW_SOURCE_DIR + kSmall));
  model::InferenceSettings s = planner.weights().config.defaults;
  s.K = K;
  planner.plan(scene, 31, s);
  return frame_stats(scene, 31, planner.trace(), planner.weights().config.arch.heads);
}

TEST(FailureRankings, ACollisionWithANeighbourIsNotUnseen) {
  const FrameStats st = stats_with_k(3);
  ASSERT_NE(st.explanation.find("#56 was a neighbour"), std::string::npos) << st.explanation;
  EXPECT_EQ(st.unseen_collision_agent, -1);
  EXPECT_LT(st.unseen_collision_m, 0);
}

TEST(FailureRankings, ACollisionWithATrimmedAgentIsUnseenAtItsDistance) {
  const FrameStats st = stats_with_k(1);
  ASSERT_GE(st.unseen_collision_agent, 0) << st.explanation;
  const Scene scene = load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  const Frame& f = scene.frames[31];
  const AgentState* a = f.find_agent(st.unseen_collision_agent);
  ASSERT_TRUE(a);
  EXPECT_NEAR(st.unseen_collision_m, std::hypot(a->pose.x - f.ego.pose.x, a->pose.y - f.ego.pose.y),
              1e-9);
}

TEST(FailureRankings, AttentionOnAStaticAgentIsFound) {
  Scene scene = load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  FramePlanner planner(model::ModelWeights::load(GW_SOURCE_DIR + kSmall));
  const model::InferenceSettings s = planner.weights().config.defaults;
  planner.plan(scene, 31, s);
  EXPECT_EQ(frame_stats(scene, 31, planner.trace(), 2).static_attention_agent, -1);  // all cars
  // The same trace with its first neighbour relabelled a traffic cone.
  const int row = planner.trace().selection.index.at(0);
  scene.frames[31].agents[static_cast<std::size_t>(row)].cls = AgentClass::TrafficCone;
  const FrameStats st = frame_stats(scene, 31, planner.trace(), 2);
  EXPECT_EQ(st.static_attention_agent, scene.frames[31].agents[static_cast<std::size_t>(row)].id);
  const nn::Mat mean = planner.trace().ecig_attn_mean(2);
  EXPECT_NEAR(st.static_attention, mean.col(0).mean(), 1e-6);
  EXPECT_GT(st.static_attention, 0.0);
}

}  // namespace

}  // namespace gw::debug
