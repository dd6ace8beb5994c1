#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../support/source_dir.hpp"
#include "gw/debug/recorded_plan.hpp"
#include "gw/debug/session.hpp"
#include "gw/eval/evaluation.hpp"
#include "gw/metrics/collision_explanation.hpp"
#include "gw/metrics/planning_metrics.hpp"
#include "gw/safetensors.hpp"
#include "gw/scene_io.hpp"

namespace gw::debug {

namespace {

// A built-in scene whose frames carry recorded.plan: mode 0 a plan going backwards, mode 1 (the
// more confident) the constant-velocity plan, both written in the scene frame as a user's
// recorder would.
Scene scene_with_recorded_cv_plans() {
  Scene s = load_scene(GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json");
  SafeTensorsWriter w;
  for (std::size_t k = 0; k < s.frames.size(); ++k) {
    const Pose& e = s.frames[k].ego.pose;
    const double c = std::cos(e.yaw), sn = std::sin(e.yaw);
    const auto cv = metrics::constant_velocity_plan(s, k);
    std::vector<float> plan;
    for (int m = 0; m < 2; ++m) {
      for (const Point2& p : cv) {
        const double x = m == 1 ? p.x : -p.x, y = m == 1 ? p.y : -p.y;
        plan.push_back(static_cast<float>(e.x + c * x - sn * y));
        plan.push_back(static_cast<float>(e.y + sn * x + c * y));
      }
    }
    w.add(frame_tensor_name(k, tensor_names::kRecordedPlan), DType::F32,
          {2, static_cast<std::int64_t>(cv.size()), 2}, plan);
    const std::vector<float> conf{0.1f, 0.9f};
    w.add(frame_tensor_name(k, tensor_names::kRecordedPlanConfidence), DType::F32, {2}, conf);
  }
  s.tensors = std::make_shared<SafeTensorsFile>(
      SafeTensorsFile::parse(FileBytes::of("recorded.safetensors", w.bytes())));
  return s;
}

}  // namespace

TEST(RecordedPlan, ModesInEgoCoordinatesAndTheMostConfidentChosen) {
  const Scene s = scene_with_recorded_cv_plans();
  ASSERT_TRUE(has_recorded_plans(s));
  const auto plan = recorded_plan(s, 20);
  ASSERT_TRUE(plan);
  ASSERT_EQ(plan->modes.size(), 2u);
  EXPECT_EQ(plan->chosen, 1);
  const auto cv = metrics::constant_velocity_plan(s, 20);
  ASSERT_EQ(plan->chosen_plan().size(), cv.size());
  for (std::size_t k = 0; k < cv.size(); ++k) {
    EXPECT_NEAR(plan->chosen_plan()[k].x, cv[k].x, 1e-3);  // float storage of world coordinates
    EXPECT_NEAR(plan->chosen_plan()[k].y, cv[k].y, 1e-3);
  }
  const Scene plain = load_scene(GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json");
  EXPECT_FALSE(recorded_plan(plain, 20));
  EXPECT_FALSE(has_recorded_plans(plain));
}

// eval --recorded scores the recorded plans as any planner's: recorded constant-velocity plans
// give the constant-velocity row.
TEST(RecordedPlan, EvaluatedLikeAnyPlanner) {
  const std::vector<Scene> scenes{scene_with_recorded_cv_plans()};
  const eval::EvalRow rec = eval::evaluate_recorded(scenes);
  const eval::EvalRow cv = eval::evaluate_constant_velocity(scenes);
  EXPECT_EQ(rec.method, "recorded");
  EXPECT_EQ(rec.frames, cv.frames);
  for (std::size_t h = 0; h < 6; ++h) {
    EXPECT_NEAR(rec.l2[h], cv.l2[h], 1e-3) << h;
    EXPECT_NEAR(rec.collision[h], cv.collision[h], 1e-9) << h;
  }
}

// Without a model the session shows the recording: its plan, and the collisions of that plan.
TEST(RecordedPlan, IsTheSessionsPlanSourceWithoutAModel) {
  Session session;
  session.set_scene(std::make_shared<Scene>(scene_with_recorded_cv_plans()));
  session.set_frame(20);
  session.update();
  EXPECT_EQ(session.plan_source(), PlanSource::Recorded);
  ASSERT_TRUE(session.recorded());
  const auto expected =
      metrics::explain_collisions(session.scene(), 20, session.recorded()->chosen_plan());
  ASSERT_EQ(session.plan_collisions().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(session.plan_collisions()[i].agent_id, expected[i].agent_id);
    EXPECT_EQ(session.plan_collisions()[i].step, expected[i].step);
  }
  session.set_plan_source(PlanSource::Model);  // not available: the recording stays
  EXPECT_EQ(session.plan_source(), PlanSource::Recorded);
}

}  // namespace gw::debug
