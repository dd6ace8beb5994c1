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
  const auto weights = model::ModelWeights::load(std::string(GW_SOURCE_DIR) +
                                                 "/assets/models/runs/no_ecig-s7.safetensors");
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

// The shipped demo model has every path of its recipe: anchor plans, the planning queries'
// attention to the alpha-weighted motion queries, the score head and traffic lights in the map.
TEST(ReplanAllocations, NoneAfterWarmUpForTheDemoModel) {
#ifndef GW_COUNTS_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is off under sanitizers";
#else
  const auto weights = model::ModelWeights::load(std::string(GW_SOURCE_DIR) +
                                                 "/assets/models/graphworld-demo.safetensors");
  const model::Architecture& a = weights->config.arch;
  ASSERT_TRUE(a.plan_anchors && a.plan_attends_motion && a.plan_score_head && a.map_signals);
  const Scene scene =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  const auto in = model::build_model_inputs(scene, 20, a);
  model::Encoders encoders(weights);
  model::EncodedFrame enc;
  encoders.run(in, enc);
  model::GraphWorldHead head(weights);
  model::Trace tr;
  EXPECT_EQ(allocations_after_warm_up([&] { head.replan(in, enc, weights->config.defaults, tr); }),
            0)
      << "allocations in one replan";
#endif
}

}  // namespace gw
