// C++ head vs the PyTorch reference at nuScenes scale (C=256, 8 heads, N=900 anchors, M=6,
// M_ego=6, T=12, K=8, S=2): the fixture is regenerated with python3-torch by ctest first.

#include <gtest/gtest.h>

#include <cstdlib>

#include "head_fixture.hpp"

namespace gw {

namespace {

nn::Mat to_mat(const TensorView& t, Eigen::Index rows, Eigen::Index cols) {
  nn::Mat m(rows, cols);
  EXPECT_EQ(static_cast<std::size_t>(m.size()), t.numel()) << t.name;
  t.copy_to(std::span<float>(m.data(), static_cast<std::size_t>(m.size())));
  return m;
}

}  // namespace

TEST(HeadParityFull, EveryCaseMatchesAtNuScenesScale) {
  const char* dir = std::getenv("GW_HEAD_FULL_DIR");
  ASSERT_NE(dir, nullptr) << "run through ctest: a fixture step writes the full-size fixture";
  auto weights = model::ModelWeights::load(std::string(dir) + "/weights.safetensors");
  const test::HeadFixture fx(std::string(dir) + "/fixture.safetensors");
  const auto& a = weights->config.arch;
  ASSERT_EQ(a.C, 256);
  ASSERT_EQ(a.heads, 8);
  const TensorView& hist = fx.tensor("input.agent_hist");
  const auto N = static_cast<Eigen::Index>(hist.shape[1]);
  ASSERT_EQ(N, 900);

  model::ModelInputs in;
  in.agent_hist = to_mat(hist, N, a.L * model::kStateDim);
  in.ego_hist = to_mat(fx.tensor("input.ego_hist"), a.L, model::kStateDim);
  for (Eigen::Index i = 0; i < N; ++i) in.agent_ids.push_back(i);
  in.agent_class.assign(static_cast<std::size_t>(N), 0);
  in.agent_size = nn::Mat::Zero(N, 2);
  in.map_pts.resize(0, a.map_points * 2);
  model::EncodedFrame enc;
  enc.f = to_mat(fx.tensor("input.f_agents"), N, a.C);
  enc.f_ego = to_mat(fx.tensor("input.f_ego"), 1, a.C).row(0);
  enc.q_motion = to_mat(fx.tensor("input.q_motion"), N * a.M, a.C);
  enc.q_ego = to_mat(fx.tensor("input.q_ego"), a.M_ego, a.C);
  enc.map_pooled = to_mat(fx.tensor("input.map_pooled"), 1, a.C).row(0);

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

}  // namespace gw
