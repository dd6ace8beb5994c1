#include <gtest/gtest.h>

#include "../support/source_dir.hpp"
#include "gw/metrics/collision_explanation.hpp"
#include "gw/metrics/planning_metrics.hpp"
#include "gw/scene_io.hpp"

namespace gw::metrics {

namespace {

// Ego at the origin heading +x; ground truth standing still; a car parked 10 m ahead and a
// pedestrian 20 m ahead, both for four steps of 0.5 s.
Scene scene_with_obstacles() {
  Scene s;
  s.period = 0.5;
  s.future_steps = 4;
  Frame f;
  for (int k = 1; k <= 4; ++k) f.ego.future.push_back({0, 0, 0});
  AgentState car;
  car.id = 21;
  car.cls = AgentClass::Car;
  car.size = {4.0, 2.0, 1.5};
  car.pose = {10, 0, 0};
  AgentState walker = car;
  walker.id = 5;
  walker.cls = AgentClass::Pedestrian;
  walker.size = {0.6, 0.6, 1.7};
  walker.pose = {20, 0, 0};
  for (int k = 0; k < 4; ++k) {
    car.future.push_back(car.pose);
    walker.future.push_back(walker.pose);
  }
  f.agents = {car, walker};
  s.frames.push_back(f);
  return s;
}

}  // namespace

TEST(CollisionExplanation, NamesTheAgentTheStepAndTheDepth) {
  const Scene s = scene_with_obstacles();
  // 3 m per step: the ego box (4.084 long, centre 0.5 m ahead) reaches the car's box at step 2.
  const auto hits = explain_collisions(s, 0, {{3, 0}, {6, 0}, {9, 0}, {12, 0}});
  ASSERT_EQ(hits.size(), 3u);
  EXPECT_EQ(hits[0].step, 1);
  EXPECT_DOUBLE_EQ(hits[0].time_s, 1.0);
  EXPECT_EQ(hits[0].agent_id, 21);
  EXPECT_EQ(hits[0].agent_class, AgentClass::Car);
  // Ego centre at 6.5, half length 2.042; car from 8 to 12: 0.542 m deep along x.
  EXPECT_NEAR(hits[0].depth_m, 6.5 + kEgoLength / 2 - 8.0, 1e-9);
  EXPECT_TRUE(hits[0].counted);
  EXPECT_EQ(hits[1].step, 2);
  EXPECT_EQ(hits[2].step, 3);
  EXPECT_EQ(describe_first_collision(hits), "collides with car #21 at 1.0 s (0.5 m deep)");
  EXPECT_TRUE(explain_collisions(s, 0, {{0, 0}, {0, 0}, {0, 0}, {0, 0}}).empty());
  EXPECT_EQ(describe_first_collision({}), "");
}

TEST(CollisionExplanation, StepsWhereTheRecordingCollidesAreListedButNotCounted) {
  Scene s = scene_with_obstacles();
  for (Pose& p : s.frames[0].ego.future) p = {10, 0, 0};  // the recorded ego sits on the car
  const auto hits = explain_collisions(s, 0, {{10, 0}, {10, 0}, {10, 0}, {10, 0}});
  ASSERT_FALSE(hits.empty());
  for (const auto& h : hits) EXPECT_FALSE(h.counted);
  EXPECT_EQ(describe_first_collision(hits), "");
}

// The explanation and the metric agree on every frame of a built-in scene: a step is counted as a
// collision exactly when some counted overlap is listed for it.
TEST(CollisionExplanation, AgreesWithTheMetricOnABuiltInScene) {
  const Scene s = load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  int collisions = 0;
  for (std::size_t k = 0; k < s.frames.size(); ++k) {
    const auto plan = constant_velocity_plan(s, k);
    const auto m = evaluate_plan(s, k, plan);
    const auto hits = explain_collisions(s, k, plan);
    if (!m) {
      EXPECT_TRUE(hits.empty());
      continue;
    }
    for (std::size_t step = 0; step < m->collision.size(); ++step) {
      bool listed = false;
      for (const auto& h : hits) listed |= h.counted && h.step == static_cast<int>(step);
      EXPECT_EQ(listed, m->collision[step] != 0) << "frame " << k << " step " << step;
      collisions += m->collision[step];
    }
  }
  EXPECT_GT(collisions, 0);  // the scene has some, or the test shows nothing
}

}  // namespace gw::metrics
