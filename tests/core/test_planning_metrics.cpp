#include <gtest/gtest.h>

#include <cmath>

#include "gw/metrics/planning_metrics.hpp"

namespace gw::metrics {

namespace {

// Ego at the origin heading +x, ground truth 1 m per step along x, four steps of 0.5 s.
Scene straight_scene() {
  Scene s;
  s.period = 0.5;
  s.future_steps = 4;
  Frame f;
  for (int k = 1; k <= 4; ++k) f.ego.future.push_back({double(k), 0, 0});
  s.frames.push_back(f);
  return s;
}

AgentState parked_car(double x, double y, int steps) {
  AgentState a;
  a.id = 7;
  a.size = {4.0, 2.0, 1.5};
  a.pose = {x, y, 0};
  for (int k = 0; k < steps; ++k) a.future.push_back({x, y, 0});
  return a;
}

}  // namespace

TEST(PlanningMetrics, L2PerStepAndRunningMeans) {
  const Scene s = straight_scene();
  const auto m = evaluate_plan(s, 0, {{1, 1}, {2, 1}, {3, 1}, {4, 1}});
  ASSERT_TRUE(m);
  for (double d : m->l2) EXPECT_DOUBLE_EQ(d, 1.0);
  const auto last_off = evaluate_plan(s, 0, {{1, 0}, {2, 0}, {3, 0}, {5, 0}});
  ASSERT_TRUE(last_off);
  EXPECT_DOUBLE_EQ(l2_up_to(*last_off, 2), 0.0);   // 1 s
  EXPECT_DOUBLE_EQ(l2_up_to(*last_off, 4), 0.25);  // 2 s: mean of 0, 0, 0, 1

  HorizonAccumulator acc(0.5);
  acc.add(*m);
  acc.add(*last_off);
  EXPECT_EQ(acc.frames(), 2);
  EXPECT_DOUBLE_EQ(acc.l2_at(1.0), 0.5);    // (1 + 0) / 2
  EXPECT_DOUBLE_EQ(acc.l2_at(2.0), 0.625);  // (1 + 0.25) / 2
  EXPECT_TRUE(std::isnan(acc.l2_at(3.0)));  // past the plan
}

TEST(PlanningMetrics, PlanInEgoCoordinatesIsRotatedIntoTheScene) {
  Scene s = straight_scene();
  s.frames[0].ego.pose = {10, 5, M_PI / 2};  // heading +y
  s.frames[0].ego.future.clear();
  for (int k = 1; k <= 4; ++k) s.frames[0].ego.future.push_back({10, 5.0 + k, M_PI / 2});
  const auto m = evaluate_plan(s, 0, {{1, 0}, {2, 0}, {3, 0}, {4, 0}});  // straight ahead
  ASSERT_TRUE(m);
  for (double d : m->l2) EXPECT_NEAR(d, 0.0, 1e-12);
}

TEST(PlanningMetrics, CollisionUsesTheShiftedEgoBox) {
  Scene s = straight_scene();
  s.frames[0].agents.push_back(parked_car(10, 0, 4));  // occupies x in [8, 12]
  // Step 2 at x = 6: the box centre is 6.5, its front 6.5 + 2.042 = 8.542 > 8.
  const auto m = evaluate_plan(s, 0, {{3, 0}, {6, 0}, {9.5, 0}, {10, 0}});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->collision, (std::vector<char>{0, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(collision_up_to(*m, 2), 0.5);
  EXPECT_DOUBLE_EQ(collision_up_to(*m, 4), 0.75);
  // Front at 5.5 + 2.042 = 7.542 < 8: clear.
  const auto clear = evaluate_plan(s, 0, {{3, 0}, {5, 0}, {5, 0}, {5, 0}});
  ASSERT_TRUE(clear);
  EXPECT_EQ(clear->collision, (std::vector<char>{0, 0, 0, 0}));

  HorizonAccumulator acc(0.5);
  acc.add(*m);
  acc.add(*clear);
  EXPECT_DOUBLE_EQ(acc.collision_percent_at(1.0), 25.0);  // (0.5 + 0) / 2
  EXPECT_DOUBLE_EQ(acc.collision_percent_at(2.0), 37.5);  // (0.75 + 0) / 2
}

TEST(PlanningMetrics, AStandingPlanKeepsTheStartHeading) {
  Scene s = straight_scene();
  // A car beside the ego: its box spans y in [1.6, 3.6]; the ego box (half width 0.925) is clear
  // while it points along x, but turned by 90 degrees it would reach y = 0.5 + 2.042 > 1.6.
  s.frames[0].agents.push_back(parked_car(0.5, 2.6, 4));
  // A jittering stop: sideways centimetre steps, 5 cm from the start at the end (< 0.5 m).
  const auto m = evaluate_plan(s, 0, {{0, 0.03}, {0, 0.05}, {0.01, 0.05}, {0, 0.05}});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->collision, (std::vector<char>{0, 0, 0, 0}));
  // The same sideways steps on a moving plan (ends 0.6 m away) do turn the box.
  const auto moving = evaluate_plan(s, 0, {{0, 0.03}, {0, 0.6}, {0, 0.6}, {0, 0.6}});
  ASSERT_TRUE(moving);
  EXPECT_EQ(moving->collision[0], 1);
}

TEST(PlanningMetrics, StepsWhereTheGroundTruthCollidesAreNotCounted) {
  Scene s = straight_scene();
  // An agent on the ground-truth path at step 1 only (its future ends there).
  AgentState a = parked_car(1.5, 0, 1);
  s.frames[0].agents.push_back(a);
  const auto m = evaluate_plan(s, 0, {{1, 0}, {2, 0}, {3, 0}, {4, 0}});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->gt_collides, (std::vector<char>{1, 0, 0, 0}));
  EXPECT_EQ(m->collision, (std::vector<char>{0, 0, 0, 0}));
}

TEST(PlanningMetrics, IncompleteGroundTruthIsSkipped) {
  Scene s = straight_scene();
  s.frames[0].ego.future.resize(3);
  EXPECT_FALSE(evaluate_plan(s, 0, {{1, 0}, {2, 0}, {3, 0}, {4, 0}}));
  EXPECT_FALSE(evaluate_plan(s, 0, {}));
}

TEST(PlanningMetrics, ConstantVelocityBaselineInEgoCoordinates) {
  Scene s = straight_scene();
  s.frames[0].ego.pose = {0, 0, M_PI / 2};  // heading +y, moving +x: to the ego's right
  s.frames[0].ego.vx = 2;
  const auto plan = constant_velocity_plan(s, 0);
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_NEAR(plan[0].x, 0.0, 1e-12);
  EXPECT_NEAR(plan[0].y, -1.0, 1e-12);
  EXPECT_NEAR(plan[3].y, -4.0, 1e-12);
}

}  // namespace gw::metrics

namespace gw::metrics {

namespace {

// straight_scene's frame followed by the frames the recording has after it: an agent that is not
// in frame 0 enters at frame `enters` and stands on the ego's planned path at x = 3.
Scene scene_with_a_later_agent(std::size_t enters, AgentClass cls) {
  Scene s = straight_scene();
  for (int k = 1; k <= 4; ++k) {
    Frame f;
    f.timestamp = 0.5 * k;
    if (static_cast<std::size_t>(k) >= enters) {
      AgentState a = parked_car(3, 0, 0);
      a.id = 40;
      a.cls = cls;
      f.agents.push_back(a);
    }
    s.frames.push_back(f);
  }
  return s;
}

}  // namespace

TEST(PlanningMetrics, AgentsThatEnterLaterCountFromTheFrameTheyAppearIn) {
  // The plan runs 5 m left of the ground truth, and so does the agent: only the plan hits it.
  Scene s = scene_with_a_later_agent(3, AgentClass::Pedestrian);
  for (auto& f : s.frames) {
    for (auto& a : f.agents) a.pose.y = 5;  // off the ground truth's lane
  }
  const std::vector<Point2> plan{{1, 5}, {2, 5}, {3, 5}, {4, 5}};
  const auto m = evaluate_plan(s, 0, plan);
  ASSERT_TRUE(m);
  // Step k (0-based) is frame k + 1: the agent is there from frame 3, so from step 2.
  EXPECT_EQ(m->collision, (std::vector<char>{0, 0, 1, 1}));
  EXPECT_EQ(m->collision_moving, (std::vector<char>{0, 0, 1, 1}));
  EXPECT_EQ(m->collision_static, (std::vector<char>{0, 0, 0, 0}));
  std::vector<FutureBox> boxes;
  ground_truth_boxes(s, 0, 1, boxes);
  EXPECT_TRUE(boxes.empty());
  ground_truth_boxes(s, 0, 2, boxes);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].id, 40);
}

TEST(PlanningMetrics, ALaterFrameAtAnotherTimeIsNotUsed) {
  Scene s = scene_with_a_later_agent(1, AgentClass::TrafficCone);
  for (auto& f : s.frames) {
    for (auto& a : f.agents) a.pose.y = 5;
  }
  s.frames[2].timestamp = 1.3;  // a gap in the recording: frame 2 is not 2 periods after frame 0
  const auto m = evaluate_plan(s, 0, {{1, 5}, {2, 5}, {3, 5}, {4, 5}});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->collision, (std::vector<char>{1, 0, 1, 1}));
  EXPECT_EQ(m->collision_static, m->collision);  // a cone is a static object
  EXPECT_EQ(m->collision_moving, (std::vector<char>{0, 0, 0, 0}));
}

TEST(PlanningMetrics, AnAgentPresentNowUsesItsOwnFutureNotTheLaterFrame) {
  Scene s = scene_with_a_later_agent(1, AgentClass::Car);
  AgentState now = parked_car(3, 5, 4);
  now.id = 40;  // the same track, present in frame 0 with a future at y = 5
  s.frames[0].agents.push_back(now);
  // The later frames put it at y = 0 on the ground truth; its own future (y = 5) wins.
  const auto m = evaluate_plan(s, 0, {{1, 5}, {2, 5}, {3, 5}, {4, 5}});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->gt_collides, (std::vector<char>{0, 0, 0, 0}));
  EXPECT_EQ(m->collision, (std::vector<char>{1, 1, 1, 1}));
}

// A detector's recording: every later agent has a score. One that is labelled nowhere (no future
// in its frame or the frame before) is a false positive, not a box.
TEST(PlanningMetrics, AFalsePositiveDetectionEnteringLaterIsNoBox) {
  Scene s = scene_with_a_later_agent(2, AgentClass::Car);
  for (auto& f : s.frames) {
    for (auto& a : f.agents) {
      a.pose.y = 5;
      a.score = 0.3;
    }
  }
  const auto m = evaluate_plan(s, 0, {{1, 5}, {2, 5}, {3, 5}, {4, 5}});
  ASSERT_TRUE(m);
  EXPECT_EQ(m->collision, (std::vector<char>{0, 0, 0, 0}));
  std::vector<FutureBox> boxes;
  ground_truth_boxes(s, 0, 2, boxes);
  EXPECT_TRUE(boxes.empty());
}

TEST(PlanningMetrics, ALabelledDetectionEnteringLaterIsTakenFromItsLabel) {
  Scene s = scene_with_a_later_agent(2, AgentClass::Car);
  for (std::size_t k = 2; k < s.frames.size(); ++k) {
    AgentState& a = s.frames[k].agents.at(0);
    a.score = 0.9;
    a.pose.y = 5.4;  // the detection, jittered
    for (std::size_t j = k + 1; j < s.frames.size(); ++j) a.future.push_back({3, 5, 0});
  }
  std::vector<FutureBox> boxes;
  // Step 1 is frame 2, where the track starts: its own detection, labelled there.
  ground_truth_boxes(s, 0, 1, boxes);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(boxes[0].box.y, 5.4);
  // Steps 2 and 3: the label frame 2 and 3 give for that time, not the detection.
  for (std::size_t step : {2u, 3u}) {
    ground_truth_boxes(s, 0, step, boxes);
    ASSERT_EQ(boxes.size(), 1u) << step;
    EXPECT_DOUBLE_EQ(boxes[0].box.y, 5.0) << step;
  }
  // The last frame has no future at all, yet the track is labelled the frame before.
  ASSERT_TRUE(s.frames.back().agents.at(0).future.empty());
}

}  // namespace gw::metrics
