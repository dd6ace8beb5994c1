// C++ head vs the PyTorch reference on the committed small fixture (tests/fixtures/head_small,
// written by python/graphworld/make_fixture.py --size small): every trace tensor, every case.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "../support/source_dir.hpp"
#include "gw/model/encoders.hpp"
#include "gw/model/model_inputs.hpp"
#include "gw/model/plan_attention.hpp"
#include "gw/scene_io.hpp"
#include "head_fixture.hpp"

namespace gw {

namespace {

constexpr double kTolerance = 1e-5;

// GW_HEAD_SMALL_DIR points the same tests at a fixture the reference writes at test time (the
// module ablations).
std::string fixture_dir() {
  if (const char* dir = std::getenv("GW_HEAD_SMALL_DIR")) return dir;
  return std::string(GW_SOURCE_DIR) + "/tests/fixtures/head_small";
}

class HeadParitySmall : public ::testing::Test {
 protected:
  void SetUp() override {
    weights = model::ModelWeights::load(fixture_dir() + "/weights.safetensors");
    fx = std::make_unique<test::HeadFixture>(fixture_dir() + "/fixture.safetensors");
    const auto& meta = fx->file.metadata();
    scene = load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/" + meta.at("scene"));
    frame = std::stoul(meta.at("frame"));
    inputs = model::build_model_inputs(scene, frame, weights->config.arch);
  }
  std::shared_ptr<const model::ModelWeights> weights;
  std::unique_ptr<test::HeadFixture> fx;
  Scene scene;
  std::size_t frame = 0;
  model::ModelInputs inputs;
};

}  // namespace

TEST_F(HeadParitySmall, SceneFeaturesMatchThePythonFeaturizer) {
  const auto& a = weights->config.arch;
  test::expect_matches("agent_hist", inputs.agent_hist, fx->tensor("input.agent_hist"), 1e-6);
  test::expect_matches("agent_class", inputs.agent_class, fx->tensor("input.agent_class"), 0);
  test::expect_matches("agent_size", inputs.agent_size, fx->tensor("input.agent_size"), 1e-6);
  test::expect_matches("ego_hist", inputs.ego_hist, fx->tensor("input.ego_hist"), 1e-6);
  EXPECT_EQ(inputs.command, static_cast<int>(fx->tensor("input.command").at(0)));
  test::expect_matches("map_pts", inputs.map_pts, fx->tensor("input.map_pts"), 1e-6);
  test::expect_matches("map_type", inputs.map_type, fx->tensor("input.map_type"), 0);
  if (fx->has("input.map_signal")) {  // the committed fixture predates traffic lights
    test::expect_matches("map_signal", inputs.map_signal, fx->tensor("input.map_signal"), 0);
    if (a.map_signals) {  // the fixture's frame must show lights, or the path goes untested
      EXPECT_GT(std::count_if(inputs.map_signal.begin(), inputs.map_signal.end(),
                              [](int s) { return s > 0; }),
                0);
    }
  }
  EXPECT_EQ(inputs.agent_hist.cols(), a.L * model::kStateDim);
  EXPECT_GT(inputs.agents(), 3);
}

TEST_F(HeadParitySmall, EncodersMatch) {
  model::Encoders encoders(weights);
  model::EncodedFrame enc;
  encoders.run(inputs, enc);
  test::expect_matches("f_agents", enc.f, fx->tensor("case0.f_agents"), kTolerance);
  test::expect_matches("f_ego", enc.f_ego, fx->tensor("case0.f_ego"), kTolerance);
  test::expect_matches("q_ego", enc.q_ego, fx->tensor("case0.q_ego"), kTolerance);
  test::expect_matches("q_motion", enc.q_motion, fx->tensor("case0.q_motion"), kTolerance);
  test::expect_matches("map_elements", enc.map_elements, fx->tensor("case0.map_elements"),
                       kTolerance);
  test::expect_matches("map_pooled", enc.map_pooled, fx->tensor("case0.map_pooled"), kTolerance);
}

// Both ways of computing the motion queries' first layers are held to the reference: the one for
// encoder-made queries (agent and mode parts apart) and the one for any recorded queries.
TEST_F(HeadParitySmall, EveryCaseAndProbeMatches) {
  model::Encoders encoders(weights);
  model::EncodedFrame enc;
  encoders.run(inputs, enc);
  ASSERT_TRUE(enc.q_motion_is_f_plus_mode);
  model::GraphWorldHead head(weights);
  for (bool factored : {true, false}) {
    SCOPED_TRACE(factored ? "agent and mode parts apart" : "every (agent, mode) pair");
    enc.q_motion_is_f_plus_mode = factored;
    for (std::size_t i = 0; i < fx->cases.size(); ++i) {
      SCOPED_TRACE("case " + std::to_string(i) + ": " + fx->cases[i].dump());
      model::InferenceSettings s = fx->settings(i);
      // The fixture excludes agents by row; the head takes track ids.
      std::set<std::int64_t> ids;
      for (auto row : s.excluded) ids.insert(inputs.agent_ids[static_cast<std::size_t>(row)]);
      s.excluded = ids;
      model::Trace tr;
      head.replan(inputs, enc, s, tr);
      test::expect_trace_matches(*fx, i, tr, kTolerance);
      // The plans attend to the selected neighbours' modes and W_ego only: per slot, all of it.
      const nn::Mat by_slot =
          model::plan_attention_by_slot(tr.decoded.plan_motion_attn, weights->config.arch.heads, -1,
                                        tr.selection, inputs.agents());
      for (Eigen::Index q = 0; q < by_slot.rows(); ++q)
        EXPECT_NEAR(by_slot.row(q).sum(), 1.0, kTolerance) << "plan query " << q;
      for (std::size_t j = 0; j < fx->probe_times.size(); ++j) {
        nn::Mat w_t;
        model::Decoded d;
        head.probe(tr, inputs, enc, static_cast<float>(fx->probe_times[j]), w_t, d);
        test::expect_probe_matches(*fx, i, j, w_t, d, kTolerance);
      }
    }
  }
}

}  // namespace gw
