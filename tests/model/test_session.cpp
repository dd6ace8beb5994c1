#include <gtest/gtest.h>

#include <memory>

#include "../support/source_dir.hpp"
#include "gw/debug/session.hpp"
#include "gw/scene_io.hpp"

namespace gw::debug {

namespace {

void open_session(Session& s) {
  s.set_series_in_background(false);
  s.open_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  s.open_model(GW_SOURCE_DIR + "/tests/fixtures/head_small/weights.safetensors");
  s.set_frame(20);
}

}  // namespace

TEST(Session, ReplansOnlyWhenSomethingChanged) {
  Session s;
  open_session(s);
  s.update();
  EXPECT_EQ(s.replans(), 1);
  s.update();
  EXPECT_EQ(s.replans(), 1);
  s.set_frame(21);
  s.update();
  EXPECT_EQ(s.replans(), 2);
  model::InferenceSettings k1 = s.settings();
  k1.K = 1;
  s.set_settings(k1);
  s.update();
  EXPECT_EQ(s.replans(), 3);
  EXPECT_EQ(s.trace().selection.index.size(), 1u);
  s.set_flow_t(0.3f);  // a probe, not a replan
  s.update();
  EXPECT_EQ(s.replans(), 3);
}

TEST(Session, InvalidParametersAreRefusedAndKeepTheOldOnes) {
  Session s;
  open_session(s);
  model::InferenceSettings bad = s.settings();
  bad.K = 0;
  EXPECT_THROW(s.set_settings(bad), std::invalid_argument);
  EXPECT_EQ(s.settings(), s.default_settings());
}

TEST(Session, FlowTimeProbeFollowsTheSolverStates) {
  Session s;
  open_session(s);
  s.update();
  const auto& tr = s.trace();
  ASSERT_EQ(tr.w_steps.size(), 3u);  // S = 2
  EXPECT_TRUE(s.w_at_flow_t().isApprox(tr.w_steps[2]));
  EXPECT_EQ(s.decoded_at_flow_t().plan_traj, tr.decoded.plan_traj);
  s.set_flow_t(0.5f);
  s.update();
  EXPECT_TRUE(s.w_at_flow_t().isApprox(tr.w_steps[1], 1e-6f));
  s.set_flow_t(0.25f);
  s.update();
  const nn::Mat mid = 0.5f * (tr.w_steps[0] + tr.w_steps[1]);
  EXPECT_TRUE(s.w_at_flow_t().isApprox(mid, 1e-5f));
}

TEST(Session, SeriesCoversEveryFrameWithStatisticsInRange) {
  Session s;
  open_session(s);
  s.update();
  ASSERT_TRUE(s.series().complete());
  const auto stats = s.series().results();
  ASSERT_EQ(stats.size(), s.frame_count());
  const std::size_t T = static_cast<std::size_t>(s.weights()->config.arch.T);
  for (std::size_t k = 0; k < stats.size(); ++k) {
    const FrameStats& st = stats[k];
    EXPECT_GE(st.attention_entropy, 0.0);
    EXPECT_LE(st.attention_entropy, 1.0 + 1e-9);
    EXPECT_GE(st.alpha_collapse, 0.0);
    EXPECT_LE(st.alpha_collapse, 1.0);
    // Scored exactly where the ground truth covers the plan.
    EXPECT_EQ(st.plan.has_value(), s.scene().frames[k].ego.future.size() >= T) << "frame " << k;
  }
}

TEST(Session, ExcludedAgentIsNeverANeighbour) {
  Session s;
  open_session(s);
  s.update();
  const auto& sel = s.trace().selection;
  ASSERT_GE(sel.selected(), 1);
  const std::int64_t first = s.planner().inputs().agent_ids[static_cast<std::size_t>(sel.index[0])];
  model::InferenceSettings ex = s.settings();
  ex.excluded.insert(first);
  s.set_settings(ex);
  s.update();
  for (int row : s.trace().selection.index) {
    if (row < 0) continue;
    EXPECT_NE(s.planner().inputs().agent_ids[static_cast<std::size_t>(row)], first);
  }
}

// The collision explanation follows the plan the metrics score: listed exactly where the metric
// counts a step, and the failure finder's line names the first partner and whether the model saw
// it. Frame 31 of this scene collides with the small model (parked car #56, a neighbour).
TEST(Session, CollisionsAreExplainedWhereTheMetricCountsThem) {
  Session s;
  open_session(s);
  int explained = 0;
  for (std::size_t k = 0; k < s.frame_count(); ++k) {
    s.set_frame(k);
    s.update();
    const auto& m = s.plan_metrics();
    const std::string line =
        explain_frame(s.scene(), k, s.trace(), s.plan_collisions(), s.settings());
    EXPECT_EQ(s.plan_explanation(), line);
    bool any = false;
    if (m) {
      for (std::size_t step = 0; step < m->collision.size(); ++step) {
        bool listed = false;
        for (const auto& c : s.plan_collisions())
          listed |= c.counted && c.step == static_cast<int>(step);
        EXPECT_EQ(listed, m->collision[step] != 0) << "frame " << k << " step " << step;
        any |= m->collision[step] != 0;
      }
    }
    EXPECT_EQ(any, !line.empty()) << "frame " << k << ": " << line;
    explained += !line.empty();
  }
  EXPECT_GT(explained, 0);
  s.set_frame(31);
  s.update();
  EXPECT_EQ(
      explain_frame(s.scene(), 31, s.trace(), s.plan_collisions(), s.settings()).substr(0, 61),
      "collides with car #56 at 0.5 s (1.2 m deep); #56 was a neighb");
  EXPECT_NE(explain_frame(s.scene(), 31, s.trace(), s.plan_collisions(), s.settings())
                .find("predicted to move 4.1 m by then, moved "
                      "0.0 m"),
            std::string::npos);
}

namespace {

// urban_stop_and_go with the small model at frame 31, where the plan hits car #56; the agent
// `weak_id` there is given detection score 0.2.
void open_frame_31_with_a_weak_detection(Session& s, std::int64_t weak_id) {
  s.set_series_in_background(false);
  auto scene = std::make_shared<Scene>(
      load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json"));
  for (AgentState& a : scene->frames[31].agents) {
    if (a.id == weak_id) a.score = 0.2;
  }
  s.set_scene(scene);
  s.open_model(GW_SOURCE_DIR + "/tests/fixtures/head_small/weights.safetensors");
  s.set_frame(31);
}

}  // namespace

// A trimmed collision partner: the line says who held the slots. With K = 1 at frame 31, car #14
// (3.6 m) takes the one slot from car #56 (3.7 m), which the plan hits; scored as a weak
// detection, #14 is named as such.
TEST(Session, ATrimmedPartnerSaysWhoHeldTheSlots) {
  Session s;
  open_frame_31_with_a_weak_detection(s, 14);
  model::InferenceSettings k1 = s.settings();
  k1.K = 1;
  s.set_settings(k1);
  s.update();
  ASSERT_EQ(s.trace().selection.selected(), 1);
  const std::string line = s.plan_explanation();
  EXPECT_NE(line.find("#56 was within tau but trimmed by K (its 1 slot went to nearer agents, 1 "
                      "detection scoring below 0.5 (lowest 0.20))"),
            std::string::npos)
      << line;
}

// A partner the settings left out says which setting did, not "outside tau".
TEST(Session, APartnerLeftOutSaysWhichSettingDidIt) {
  Session s;
  open_frame_31_with_a_weak_detection(s, 56);
  model::InferenceSettings weak = s.settings();
  weak.min_score = 0.5f;
  s.set_settings(weak);
  s.update();
  EXPECT_NE(s.plan_explanation().find("#56 was left out: detection score 0.20 below min score "
                                      "0.50 (the model never saw it)"),
            std::string::npos)
      << s.plan_explanation();
  model::InferenceSettings mine = s.default_settings();
  mine.excluded = {56};
  s.set_settings(mine);
  s.update();
  EXPECT_NE(s.plan_explanation().find("#56 was excluded by you (the model never saw it)"),
            std::string::npos)
      << s.plan_explanation();
}

// The split view's right side: while shown, the other plan answers every shown-plan accessor and
// the defaults' settings; afterwards the session is as it was, and nothing was replanned.
TEST(Session, ShowOtherAnswersForTheOtherPlanAndRestores) {
  Session s;
  open_session(s);
  model::InferenceSettings k1 = s.settings();
  k1.K = 1;
  s.set_settings(k1);
  s.set_frame(31);
  s.update();
  const int replans = s.replans();
  const model::Trace* mine = &s.trace();
  const auto my_collisions = s.plan_collisions().size();
  {
    const auto other = s.show_other(std::nullopt);
    EXPECT_EQ(&s.trace(), &s.default_trace());
    EXPECT_EQ(s.settings(), s.default_settings());
    EXPECT_EQ(s.trace().selection.index.size(), static_cast<std::size_t>(s.settings().K));
    ASSERT_TRUE(s.plan_metrics());
    const auto& d = s.default_trace().decoded;
    EXPECT_EQ(s.plan_collisions().size(),
              metrics::explain_collisions(s.scene(), 31, plan_points(d, d.chosen_mode)).size());
    EXPECT_EQ(s.decoded_at_flow_t().plan_traj, d.plan_traj);
    EXPECT_THROW((void)s.show_other(PlanSource::Model), std::logic_error);
  }
  EXPECT_EQ(&s.trace(), mine);
  EXPECT_EQ(s.settings().K, 1);
  EXPECT_EQ(s.plan_collisions().size(), my_collisions);
  {
    const auto other = s.show_other(PlanSource::Recorded);  // this scene has no recording
    EXPECT_FALSE(s.has_plan());
    EXPECT_EQ(s.plan_source(), PlanSource::Model);  // not available: falls back
  }
  EXPECT_TRUE(s.has_plan());
  s.update();
  EXPECT_EQ(s.replans(), replans);
}

}  // namespace gw::debug
