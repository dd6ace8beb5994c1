// C++ head vs the PyTorch reference at nuScenes scale (C=256, 8 heads, N=900 anchors, M=6,
// M_ego=6, T=12, K=8, S=2): the fixture is regenerated with python3-torch by ctest first.

#include <gtest/gtest.h>

#include <cstdlib>

#include "head_fixture.hpp"

namespace gw {

TEST(HeadParityFull, EveryCaseMatchesAtNuScenesScale) {
  const char* dir = std::getenv("GW_HEAD_FULL_DIR");
  ASSERT_NE(dir, nullptr) << "run through ctest: a fixture step writes the full-size fixture";
  auto weights = model::ModelWeights::load(std::string(dir) + "/weights.safetensors");
  const test::HeadFixture fx(std::string(dir) + "/fixture.safetensors");
  const auto& a = weights->config.arch;
  ASSERT_EQ(a.C, 256);
  ASSERT_EQ(a.heads, 8);
  model::ModelInputs in;
  model::EncodedFrame enc;
  test::full_size_inputs(fx, a, in, enc);
  ASSERT_EQ(in.agents(), 900);

  model::GraphWorldHead head(weights);
  for (std::size_t i = 0; i < fx.cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i) + ": " + fx.cases[i].dump());
    model::Trace tr;
    head.replan(in, enc, fx.settings(i), tr);
    test::expect_trace_matches(fx, i, tr, 1e-4);
    for (std::size_t j = 0; j < fx.probe_times.size(); ++j) {
      nn::Mat w_t;
      model::Decoded d;
      head.probe(tr, in, enc, static_cast<float>(fx.probe_times[j]), w_t, d);
      test::expect_probe_matches(fx, i, j, w_t, d, 1e-4);
    }
  }
}

// At full size, motion queries made as the encoders make them (f_n + mode query m) through the
// path that keeps agent and mode parts apart, against the per-pair path the test above holds to the
// reference, on every decoded tensor.
TEST(HeadParityFull, AgentAndModePartsApartMatchThePerPairPath) {
  const char* dir = std::getenv("GW_HEAD_FULL_DIR");
  ASSERT_NE(dir, nullptr) << "run through ctest: a fixture step writes the full-size fixture";
  auto weights = model::ModelWeights::load(std::string(dir) + "/weights.safetensors");
  const test::HeadFixture fx(std::string(dir) + "/fixture.safetensors");
  const auto& a = weights->config.arch;
  model::ModelInputs in;
  model::EncodedFrame enc;
  test::full_size_inputs(fx, a, in, enc);
  const Eigen::Index N = in.agents();
  enc.q_motion.resize(N * a.M, a.C);
  for (Eigen::Index n = 0; n < N; ++n) {
    for (int m = 0; m < a.M; ++m)
      enc.q_motion.row(n * a.M + m) = enc.f.row(n) + weights->mode_queries.row(m);
  }
  model::GraphWorldHead head(weights);
  for (std::size_t i = 0; i < fx.cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i) + ": " + fx.cases[i].dump());
    model::Trace per_pair, apart;
    enc.q_motion_is_f_plus_mode = false;
    head.replan(in, enc, fx.settings(i), per_pair);
    enc.q_motion_is_f_plus_mode = true;
    head.replan(in, enc, fx.settings(i), apart);
    const model::Decoded& want = per_pair.decoded;
    const model::Decoded& got = apart.decoded;
    EXPECT_LE(test::relative_error(got.q_motion_prime, want.q_motion_prime), 1e-4);
    EXPECT_LE(test::relative_error(got.alpha, want.alpha), 1e-4);
    EXPECT_LE(test::relative_error(got.motion_logits, want.motion_logits), 1e-4);
    EXPECT_LE(test::relative_error(got.motion_traj, want.motion_traj), 1e-4);
    EXPECT_LE(test::relative_error(got.plan_traj, want.plan_traj), 1e-4);
    EXPECT_EQ(got.chosen_mode, want.chosen_mode);
  }
}

}  // namespace gw
