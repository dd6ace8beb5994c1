#include <gtest/gtest.h>

#include <cmath>

#include "gw/eval/evaluation.hpp"
#include "gw/eval/report.hpp"

namespace gw::eval {

namespace {

// The ego drives along +x at 2 m/s for `frames` frames of 0.5 s and then stops dead; its
// ground-truth future has 12 steps where the recording allows.
Scene stop_scene(int frames, int stop_frame) {
  Scene s;
  s.name = "stop";
  s.period = 0.5;
  s.future_steps = 12;
  auto x_at = [&](int k) { return k < stop_frame ? 1.0 * k : 1.0 * stop_frame; };
  for (int k = 0; k < frames; ++k) {
    Frame f;
    f.ego.pose = {x_at(k), 0, 0};
    f.ego.vx = k < stop_frame ? 2.0 : 0.0;
    for (int j = 1; j <= 12 && k + j < frames; ++j) f.ego.future.push_back({x_at(k + j), 0, 0});
    s.frames.push_back(f);
  }
  return s;
}

}  // namespace

TEST(Evaluation, ConstantVelocityIsExactWhileTheEgoKeepsItsSpeed) {
  // 40 frames, no stop: frames 0..27 have a complete 12-step future.
  const EvalRow r = evaluate_constant_velocity({stop_scene(40, 1000)});
  EXPECT_EQ(r.frames, 28);
  EXPECT_EQ(r.scenes, 1);
  for (double v : r.l2) EXPECT_NEAR(v, 0.0, 1e-12);
  for (double v : r.collision) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(r.replan_ms, 0.0);
}

TEST(Evaluation, ConstantVelocityErrorAfterAStopByHand) {
  // One frame evaluated: the ego at x=0 moving 2 m/s stops at x=1 (frame 1). Constant velocity
  // plans x = k at step k; the truth is x = 1 from step 1 on, so the per-step error is k - 1.
  const EvalRow r = evaluate_constant_velocity({stop_scene(13, 1)});
  ASSERT_EQ(r.frames, 1);
  // Horizon 1 s = steps 1, 2: mean(0, 1) = 0.5. 2 s = steps 1..4: mean(0..3) = 1.5. 6 s: 5.5.
  EXPECT_DOUBLE_EQ(r.l2[0], 0.5);
  EXPECT_DOUBLE_EQ(r.l2[1], 1.5);
  EXPECT_DOUBLE_EQ(r.l2[5], 5.5);
  EXPECT_DOUBLE_EQ(r.l2_avg, (0.5 + 1.5 + 2.5 + 3.5 + 4.5 + 5.5) / 6);
}

TEST(Evaluation, ScenesOfDifferentPeriodsAreRefused) {
  Scene a = stop_scene(20, 100), b = stop_scene(20, 100);
  b.period = 0.1;
  b.name = "fast";
  EXPECT_THROW(evaluate_constant_velocity({a, b}), std::invalid_argument);
  EXPECT_THROW(evaluate_constant_velocity({}), std::invalid_argument);
}

TEST(Report, CsvHasTheDocumentedColumns) {
  EvalRow r;
  r.method = "tau=5 K=4";
  r.scenes = 2;
  r.frames = 10;
  r.l2 = {1, 2, 3, 4, 5, 6};
  r.l2_avg = 3.5;
  r.collision = {0, 0, 0.5, 1, 1, 2};
  r.replan_ms = 1.25;
  r.collision_moving = {0, 0, 0.5, 0.5, 0.5, 1};
  r.collision_moving_avg = 2.5 / 6;
  r.collision_static = {0, 0, 0, 0.5, 0.5, 1};
  r.collision_static_avg = 2.0 / 6;
  const std::string csv = csv_table({r});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "method,scenes,frames,l2_1s,l2_2s,l2_3s,l2_4s,l2_5s,l2_6s,l2_avg,col_1s,col_2s,col_3s,"
            "col_4s,col_5s,col_6s,col_avg,replan_ms,col_moving_1s,col_moving_2s,col_moving_3s,"
            "col_moving_4s,col_moving_5s,col_moving_6s,col_moving_avg,col_static_1s,col_static_2s,"
            "col_static_3s,col_static_4s,col_static_5s,col_static_6s,col_static_avg");
  EXPECT_NE(csv.find("tau=5 K=4,2,10,1.0000,2.0000,3.0000,4.0000,5.0000,6.0000,3.5000,0.0000,"
                     "0.0000,0.5000,1.0000,1.0000,2.0000,0.0000,1.250,0.0000,0.0000,0.5000,0.5000,"
                     "0.5000,1.0000,0.4167,0.0000,0.0000,0.0000,0.5000,0.5000,1.0000,0.3333"),
            std::string::npos)
      << csv;
  r.method = "a,b";
  EXPECT_NE(csv_table({r}).find("\"a,b\","), std::string::npos);
}

TEST(Report, MarkdownShowsTheAskedHorizons) {
  EvalRow r;
  r.method = "GraphWorld";
  r.l2 = {1, 2, 3, 4, 5, 6.125};
  r.collision = {0, 0, 0, 0, 0, 1.5};
  const std::string md = markdown_table({r}, {4, 5, 6}, false, true);
  EXPECT_NE(md.find("| method | frames | L2@4s (m) | L2@5s (m) | L2@6s (m) | Col.@4s (%)"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("L2@1s"), std::string::npos);
  EXPECT_NE(md.find("| GraphWorld | 0 | 4.00 | 5.00 | 6.12 | 0.00 | 0.00 | 1.50 | – |"),
            std::string::npos)
      << md;
}

TEST(Evaluation, GroundTruthOverlapsCountTheStepsWhereTheTruthItselfHitsABox) {
  // 13 frames: only frame 0 has a complete future (x = 1..12). A car stands at x = 6 for its
  // first 4 steps, then leaves the road: the truth overlaps it wherever the ego box reaches it.
  Scene s = stop_scene(13, 1000);
  AgentState car;
  car.id = 5;
  car.size = {4.0, 2.0, 1.5};
  car.pose = {6, 0, 0};
  for (int k = 0; k < 12; ++k) car.future.push_back(k < 4 ? Pose{6, 0, 0} : Pose{6, 20, 0});
  s.frames[0].agents.push_back(car);
  const GroundTruthOverlaps g = ground_truth_overlaps({s});
  EXPECT_EQ(g.frames, 1);
  EXPECT_EQ(g.frames_overlapping, 1);
  EXPECT_EQ(g.steps, 12);
  // The ego box (4.084 m long, centre 0.5 m ahead) at x spans [x - 1.54, x + 2.54] and the car
  // [4, 8] in its first 4 steps: x = 1 misses it, x = 2, 3, 4 overlap it; then it is gone.
  EXPECT_EQ(g.steps_overlapping, 3);
  EXPECT_EQ(ground_truth_overlaps({stop_scene(13, 1000)}).steps_overlapping, 0);
}

}  // namespace gw::eval
