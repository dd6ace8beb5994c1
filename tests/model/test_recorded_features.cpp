#include <gtest/gtest.h>

#include "../support/source_dir.hpp"
#include "../support/test_support.hpp"
#include "gw/model/graphworld_head.hpp"
#include "gw/model/recorded_features.hpp"
#include "gw/scene_io.hpp"

namespace gw {

namespace {

std::shared_ptr<const model::ModelWeights> small_weights() {
  return model::ModelWeights::load(std::string(GW_SOURCE_DIR) +
                                   "/tests/fixtures/head_small/weights.safetensors");
}

std::vector<float> ramp(std::size_t n, float scale) {
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = scale * static_cast<float>(i % 7) - 0.5f;
  return v;
}

// The small test scene with recorded features on frame 1, channel count C.
Scene scene_with_features(const test::TempDir& dir, int C, bool with_ego_feature) {
  const Scene s = test::small_scene();
  SafeTensorsWriter w;
  w.add("frames.1.instance_features", DType::F32, {2, C}, ramp(2 * C, 0.1f));
  w.add("frames.1.motion_queries", DType::F16, {2, 3, C}, ramp(6 * C, 0.2f));
  w.add("frames.1.planning_queries", DType::F32, {3, C}, ramp(3 * C, 0.3f));
  if (with_ego_feature) w.add("frames.1.ego_feature", DType::F32, {C}, ramp(C, 0.4f));
  w.add("frames.1.map_embedding", DType::F32, {4, C}, ramp(4 * C, 0.5f));
  save_scene(s, dir.file("rec.gwscene.json"), &w);
  return load_scene(dir.file("rec.gwscene.json"));
}

}  // namespace

TEST(RecordedFeatures, TheHeadRunsOnAUsersRecordedTensors) {
  test::TempDir dir;
  const auto w = small_weights();
  const Scene s = scene_with_features(dir, 16, true);
  EXPECT_FALSE(model::has_recorded_features(s, 0));
  ASSERT_TRUE(model::has_recorded_features(s, 1));
  model::EncodedFrame enc;
  model::encoded_from_recorded(s, 1, w->config.arch, enc);
  EXPECT_EQ(enc.f.rows(), 2);
  EXPECT_FLOAT_EQ(enc.f(1, 0), 0.1f * (16 % 7) - 0.5f);
  EXPECT_EQ(enc.q_motion.rows(), 6);
  EXPECT_EQ(enc.map_elements.rows(), 4);
  EXPECT_NEAR(enc.map_pooled[0],
              (0.5f * 0 - 0.5f + 0.5f * 2 - 0.5f + 0.5f * 4 - 0.5f + 0.5f * 6 - 0.5f) / 4, 1e-6);
  const auto in = model::build_model_inputs(s, 1, w->config.arch);
  model::GraphWorldHead head(w);
  model::Trace tr;
  head.replan(in, enc, w->config.defaults, tr);
  EXPECT_EQ(tr.decoded.plan_traj.rows(), 3);
  EXPECT_TRUE(tr.decoded.plan_traj.allFinite());
  EXPECT_NEAR(tr.decoded.plan_prob.sum(), 1.0f, 1e-5);
}

TEST(RecordedFeatures, ChannelMismatchNamesTheTensor) {
  test::TempDir dir;
  const Scene s = scene_with_features(dir, 8, true);
  model::EncodedFrame enc;
  test::expect_load_error(
      [&] { model::encoded_from_recorded(s, 1, small_weights()->config.arch, enc); },
      "tensor 'frames.1.instance_features'", "the model needs shape [2, 16], found [2, 8]");
}

TEST(RecordedFeatures, MissingCompanionTensorIsNamed) {
  test::TempDir dir;
  const Scene s = scene_with_features(dir, 16, false);
  model::EncodedFrame enc;
  test::expect_load_error(
      [&] { model::encoded_from_recorded(s, 1, small_weights()->config.arch, enc); },
      "tensor 'frames.1.ego_feature'", "missing");
}

}  // namespace gw
