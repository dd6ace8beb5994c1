// A frame's recorded.* tensors as the trace every panel reads (debug::recorded_trace), their
// validation, and the session showing them without a model.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "../support/source_dir.hpp"
#include "gw/debug/recorded_trace.hpp"
#include "gw/debug/session.hpp"
#include "gw/load_error.hpp"
#include "gw/safetensors.hpp"
#include "gw/scene_io.hpp"
#include "gw/scene_validation.hpp"

namespace gw::debug {

namespace {

constexpr std::size_t kFrame = 20;

// highway_cut_in with frame 20's tensors from `add` (frame 20 has 5 agents).
Scene scene_with(const std::function<void(SafeTensorsWriter&, const Frame&)>& add) {
  Scene s = load_scene(GW_SOURCE_DIR + "/scenes/builtin/highway_cut_in.gwscene.json");
  SafeTensorsWriter w;
  const Frame& f = s.frames[kFrame];
  // Two plans straight ahead of the ego, in the scene frame; the second the more confident.
  const Pose& e = f.ego.pose;
  std::vector<float> plan;
  for (int m = 0; m < 2; ++m) {
    for (int k = 1; k <= 12; ++k) {
      const double fwd = 2.0 * k * (m + 1);
      plan.push_back(static_cast<float>(e.x + std::cos(e.yaw) * fwd));
      plan.push_back(static_cast<float>(e.y + std::sin(e.yaw) * fwd));
    }
  }
  w.add(frame_tensor_name(kFrame, tensor_names::kRecordedPlan), DType::F32, {2, 12, 2}, plan);
  w.add(frame_tensor_name(kFrame, tensor_names::kRecordedPlanConfidence), DType::F32, {2},
        std::vector<float>{0.25f, 0.75f});
  add(w, f);
  s.tensors = std::make_shared<SafeTensorsFile>(
      SafeTensorsFile::parse(FileBytes::of("rec.safetensors", w.bytes())));
  validate_scene_tensors(s, *s.tensors);
  return s;
}

std::string name(std::string_view kind) {
  return frame_tensor_name(kFrame, kind);
}

}  // namespace

TEST(RecordedTrace, MeanAttentionGivesTheAttendedAgentsNearestFirstAsOneHead) {
  const Scene s = scene_with([](SafeTensorsWriter& w, const Frame& f) {
    const auto N = static_cast<std::int64_t>(f.agents.size());
    std::vector<float> attn(static_cast<std::size_t>(2 * N), 0.0f);
    attn[1] = 0.7f, attn[3] = 0.3f;                // query 0 on rows 1 and 3
    attn[static_cast<std::size_t>(N + 3)] = 1.0f;  // query 1 on row 3
    w.add(name(tensor_names::kRecordedAttention), DType::F32, {2, N}, attn);
  });
  model::ModelInputs in;
  model::Trace tr;
  ASSERT_TRUE(recorded_trace(s, kFrame, in, tr));
  ASSERT_EQ(tr.selection.index.size(), 2u);
  const float d1 = tr.selection.distance[1], d3 = tr.selection.distance[3];
  EXPECT_EQ(tr.selection.index[0], d1 <= d3 ? 1 : 3);
  ASSERT_EQ(tr.ecig_attn.rows(), 2);  // one "head" x two queries
  ASSERT_EQ(tr.ecig_attn.cols(), 2);
  const int slot1 = tr.selection.index[0] == 1 ? 0 : 1;
  EXPECT_FLOAT_EQ(tr.ecig_attn(0, slot1), 0.7f);
  EXPECT_FLOAT_EQ(tr.ecig_attn(1, 1 - slot1), 1.0f);
  EXPECT_EQ(tr.decoded.chosen_mode, 1);
  EXPECT_NEAR(tr.decoded.plan_traj(1, 22), 48.0f, 1e-3f);  // 2 m x 12 x 2 ahead, ego frame
  EXPECT_NEAR(tr.decoded.plan_traj(1, 23), 0.0f, 1e-3f);
  EXPECT_EQ(tr.decoded.alpha.size(), 0);  // not recorded: stays empty
  EXPECT_TRUE(tr.w_steps.empty());
}

TEST(RecordedTrace, EveryRecordedTensorLandsInItsTraceField) {
  const Scene s = scene_with([](SafeTensorsWriter& w, const Frame& f) {
    const auto N = static_cast<std::int64_t>(f.agents.size());
    w.add(name(tensor_names::kRecordedNeighbours), DType::F32, {3}, std::vector<float>{4, 0, -1});
    std::vector<float> heads(2 * 2 * 3);
    for (std::size_t i = 0; i < heads.size(); ++i) heads[i] = 0.05f * static_cast<float>(i);
    w.add(name(tensor_names::kRecordedAttentionHeads), DType::F32, {2, 2, 3}, heads);
    w.add(name(tensor_names::kRecordedAlpha), DType::F32, {N, 3},
          std::vector<float>(static_cast<std::size_t>(N * 3), 0.5f));
    w.add(name(tensor_names::kRecordedWorldState), DType::F32, {3, N + 1, 4},
          std::vector<float>(static_cast<std::size_t>(3 * (N + 1) * 4), 1.0f));
    // Agent 0's three modes: its own position, in the scene frame, at every step.
    std::vector<float> motions;
    for (std::int64_t i = 0; i < N; ++i) {
      for (int m = 0; m < 3; ++m) {
        for (int k = 0; k < 12; ++k) {
          motions.push_back(static_cast<float>(f.agents[static_cast<std::size_t>(i)].pose.x));
          motions.push_back(static_cast<float>(f.agents[static_cast<std::size_t>(i)].pose.y));
        }
      }
    }
    w.add(name(tensor_names::kRecordedMotions), DType::F32, {N, 3, 12, 2}, motions);
  });
  model::ModelInputs in;
  model::Trace tr;
  ASSERT_TRUE(recorded_trace(s, kFrame, in, tr));
  EXPECT_EQ(tr.selection.index, (std::vector<int>{4, 0, -1}));
  EXPECT_EQ(tr.selection.mask, (std::vector<char>{1, 1, 0}));
  EXPECT_EQ(tr.ecig_attn.rows(), 4);  // 2 heads x 2 queries
  EXPECT_FLOAT_EQ(tr.ecig_attn(3, 2), 0.55f);
  EXPECT_EQ(tr.decoded.alpha.cols(), 3);
  ASSERT_EQ(tr.w_steps.size(), 3u);
  EXPECT_EQ(tr.row_mask.size(), static_cast<std::size_t>(in.agents() + 1));
  // Motions in ego coordinates: agent 0's mode 1 sits where the inputs put agent 0.
  EXPECT_NEAR(tr.decoded.motion_traj(1, 6), in.x(0), 1e-3f);
  EXPECT_NEAR(tr.decoded.motion_traj(1, 7), in.y(0), 1e-3f);
}

TEST(RecordedTrace, NeighbourRowsAreCheckedWhenTheSceneLoads) {
  auto with_neighbours = [](std::vector<float> rows) {
    return [rows](SafeTensorsWriter& w, const Frame&) {
      w.add(name(tensor_names::kRecordedNeighbours), DType::F32,
            {static_cast<std::int64_t>(rows.size())}, rows);
    };
  };
  for (const auto& [rows, why] : std::vector<std::pair<std::vector<float>, std::string>>{
           {{0, 0}, "slot 1 is 0: expected a distinct agent row in [0, 5)"},
           {{7}, "slot 0 is 7:"},
           {{1.5f}, "slot 0 is 1.5:"},
           {{-2}, "slot 0 is -2:"}}) {
    try {
      scene_with(with_neighbours(rows));
      ADD_FAILURE() << why << ": accepted";
    } catch (const LoadError& e) {
      EXPECT_NE(std::string(e.what()).find("tensor 'frames.20.recorded.neighbours'"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
}

TEST(RecordedTrace, AWorldStateNeedsARowPerAgentAndTheEgo) {
  try {
    scene_with([](SafeTensorsWriter& w, const Frame& f) {
      const auto N = static_cast<std::int64_t>(f.agents.size());
      w.add(name(tensor_names::kRecordedWorldState), DType::F32, {3, N, 4},
            std::vector<float>(static_cast<std::size_t>(3 * N * 4), 0.0f));
    });
    FAIL() << "accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("expected shape [S_w, N+1, C_w] with N = 5"),
              std::string::npos)
        << e.what();
  }
}

TEST(RecordedTrace, TheSessionShowsItWithoutAModel) {
  auto scene = std::make_shared<Scene>(scene_with([](SafeTensorsWriter& w, const Frame& f) {
    const auto N = static_cast<std::int64_t>(f.agents.size());
    w.add(name(tensor_names::kRecordedAlpha), DType::F32, {N, 2},
          std::vector<float>(static_cast<std::size_t>(N * 2), 0.25f));
  }));
  Session session;
  session.set_series_in_background(false);
  session.set_scene(scene);
  session.set_frame(kFrame);
  session.update();
  EXPECT_EQ(session.plan_source(), PlanSource::Recorded);
  ASSERT_TRUE(session.has_plan());
  EXPECT_EQ(session.heads(), 0);  // no attention recorded
  EXPECT_EQ(session.horizon_steps(), 12);
  EXPECT_FLOAT_EQ(session.decoded_at_flow_t().alpha(2, 1), 0.25f);
  EXPECT_FALSE(session.source_accepts("K"));
  ASSERT_TRUE(session.plan_metrics());
  // The per-frame series (metrics curve, failure finder) runs over the recording too.
  const auto ranked = session.series().results();
  ASSERT_EQ(ranked.size(), scene->frames.size());
  EXPECT_TRUE(ranked[kFrame].plan);       // the recorded frame is scored
  EXPECT_FALSE(ranked[kFrame + 1].plan);  // the others have nothing to score
  EXPECT_TRUE(session.series().complete());
  session.set_frame(kFrame + 1);  // no recording there
  session.update();
  EXPECT_FALSE(session.has_plan());
  EXPECT_FALSE(session.plan_metrics());
}

}  // namespace gw::debug
