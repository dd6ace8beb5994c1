// Counts heap allocations during a replan after warm-up. malloc is interposed in this test
// binary only (not under sanitizers, which own malloc).

#include <gtest/gtest.h>

#include "../support/source_dir.hpp"
#include "gw/model/encoders.hpp"
#include "gw/model/graphworld_head.hpp"
#include "gw/scene_io.hpp"

#include "allocation_counter.hpp"

namespace gw {

TEST(ReplanAllocations, NoneAfterWarmUpAtTheSmallConfiguration) {
#ifndef GW_COUNTS_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is off under sanitizers";
#else
  const auto weights = model::ModelWeights::load(std::string(GW_SOURCE_DIR) +
                                                 "/tests/fixtures/head_small/weights.safetensors");
  const Scene scene =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  const auto in = model::build_model_inputs(scene, 20, weights->config.arch);
  model::Encoders encoders(weights);
  model::EncodedFrame enc;
  encoders.run(in, enc);
  model::GraphWorldHead head(weights);
  model::Trace tr;
  for (const auto solver : {model::Solver::Euler, model::Solver::Heun}) {
    model::InferenceSettings s = weights->config.defaults;
    s.solver = solver;
    EXPECT_EQ(allocations_after_warm_up([&] { head.replan(in, enc, s, tr); }), 0)
        << "allocations in one replan (" << model::to_string(solver) << ")";
  }
#endif
}

// A model without ECIG runs with every agent as a key (the head's own copy of the settings): with
// an agent excluded, that copy must not allocate on every replan either.
TEST(ReplanAllocations, NoneAfterWarmUpForTheModelWithoutEcig) {
#ifndef GW_COUNTS_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is off under sanitizers";
#else
  const auto weights = model::ModelWeights::load(
      std::string(GW_SOURCE_DIR) + "/assets/models/graphworld-demo-no_ecig.safetensors");
  ASSERT_FALSE(weights->config.arch.ecig);
  const Scene scene =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  const auto in = model::build_model_inputs(scene, 20, weights->config.arch);
  model::Encoders encoders(weights);
  model::EncodedFrame enc;
  encoders.run(in, enc);
  model::GraphWorldHead head(weights);
  model::Trace tr;
  model::InferenceSettings s = weights->config.defaults;
  s.excluded = {in.agent_ids.at(0), in.agent_ids.at(1)};
  EXPECT_EQ(allocations_after_warm_up([&] { head.replan(in, enc, s, tr); }), 0)
      << "allocations in one replan";
#endif
}

}  // namespace gw
