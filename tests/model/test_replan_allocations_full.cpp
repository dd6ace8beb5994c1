// Heap allocations during a replan after warm-up at nuScenes scale (C=256, N=900 anchors, recorded
// features), on one thread and on two; the fixture is written by the reference first (ctest).

#include <gtest/gtest.h>

#include <cstdlib>

#include "allocation_counter.hpp"
#include "head_fixture.hpp"

namespace gw {

TEST(ReplanAllocationsFull, NoneAfterWarmUpAtNuScenesScale) {
#ifndef GW_COUNTS_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is off under sanitizers";
#else
  const char* dir = std::getenv("GW_HEAD_FULL_DIR");
  ASSERT_NE(dir, nullptr) << "run through ctest: a fixture step writes the full-size fixture";
  const auto weights = model::ModelWeights::load(std::string(dir) + "/weights.safetensors");
  const test::HeadFixture fx(std::string(dir) + "/fixture.safetensors");
  model::ModelInputs in;
  model::EncodedFrame enc;
  test::full_size_inputs(fx, weights->config.arch, in, enc);
  model::EncodedFrame made = enc;  // motion queries as the encoders make them
  for (Eigen::Index n = 0; n < in.agents(); ++n) {
    for (int m = 0; m < weights->config.arch.M; ++m) {
      made.q_motion.row(n * weights->config.arch.M + m) =
          made.f.row(n) + weights->mode_queries.row(m);
    }
  }
  made.q_motion_is_f_plus_mode = true;
  model::GraphWorldHead head(weights);
  model::Trace tr;
  for (int threads : {1, 2}) {
    Eigen::setNbThreads(threads);
    for (std::size_t i = 0; i < fx.cases.size(); ++i) {
      SCOPED_TRACE(std::to_string(threads) + " thread(s), case " + fx.cases[i].dump());
      const model::InferenceSettings s = fx.settings(i);
      EXPECT_EQ(allocations_after_warm_up([&] { head.replan(in, enc, s, tr); }), 0)
          << "allocations in one replan (recorded queries)";
      EXPECT_EQ(allocations_after_warm_up([&] { head.replan(in, made, s, tr); }), 0)
          << "allocations in one replan (encoder-made queries)";
    }
  }
#endif
}

}  // namespace gw
