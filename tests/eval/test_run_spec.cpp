#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "../support/source_dir.hpp"
#include "gw/eval/run_spec.hpp"
#include "gw/scene_io.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::eval {

namespace {

TEST(ShardUnits, EveryUnitLandsInExactlyOneShardAndTheSharesDifferByAtMostOne) {
  for (const std::size_t rows : {1u, 3u, 7u}) {
    for (const std::size_t scenes : {1u, 4u, 9u}) {
      for (const int count : {1, 2, 3, 5, 16}) {
        std::map<std::pair<std::size_t, std::size_t>, int> seen;
        std::vector<std::size_t> sizes;
        for (int i = 0; i < count; ++i) {
          const auto units = shard_units(rows, scenes, {i, count});
          ASSERT_EQ(units.size(), rows);
          std::size_t n = 0;
          for (std::size_t j = 0; j < rows; ++j) {
            EXPECT_TRUE(std::is_sorted(units[j].begin(), units[j].end()));
            for (const std::size_t k : units[j]) {
              ASSERT_LT(k, scenes);
              ++seen[{j, k}];
              ++n;
            }
          }
          sizes.push_back(n);
        }
        EXPECT_EQ(seen.size(), rows * scenes) << rows << "x" << scenes << " in " << count;
        for (const auto& [unit, times] : seen) EXPECT_EQ(times, 1);
        const auto [lo, hi] = std::minmax_element(sizes.begin(), sizes.end());
        EXPECT_LE(*hi - *lo, 1u) << rows << "x" << scenes << " in " << count;
      }
    }
  }
}

TEST(ShardUnits, AGridSpreadsEachSceneOverTheShards) {
  // 6 rows of a grid over 3 scenes in 3 shards: without the rotation shard 1 would get scene 1 of
  // every row (the heavy scene, say); with it, each shard gets each scene twice.
  for (int i = 0; i < 3; ++i) {
    std::vector<int> per_scene(3, 0);
    for (const auto& row : shard_units(6, 3, {i, 3})) {
      for (const std::size_t k : row) ++per_scene[k];
    }
    EXPECT_EQ(per_scene, (std::vector<int>{2, 2, 2})) << "shard " << i + 1;
  }
}

TEST(ShardUnits, MoreShardsThanUnitsLeaveSomeEmpty) {
  std::size_t total = 0;
  for (int i = 0; i < 10; ++i) {
    for (const auto& row : shard_units(2, 2, {i, 10})) total += row.size();
  }
  EXPECT_EQ(total, 4u);
  const auto last = shard_units(2, 2, {9, 10});
  EXPECT_TRUE(last[0].empty() && last[1].empty());
}

TEST(RunPlan, RowsSaySettingsAndSourceByKind) {
  RunSpec spec;
  const std::string weights = GW_SOURCE_DIR + "/tests/fixtures/head_small/weights.safetensors";
  spec.models.push_back({"small", weights, model::ModelWeights::load(weights)});
  spec.planner_command = "my-planner --fast";
  model::InferenceSettings k4;
  k4.K = 4;
  spec.rows = {{"constant velocity", RowKind::ConstantVelocity, 0, {}},
               {"recorded", RowKind::Recorded, 0, {}},
               {"K=4", RowKind::Model, 0, k4},
               {"planner", RowKind::Planner, 0, {}}};
  const std::vector<Scene> scenes{
      load_scene(GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json")};
  const RunPlan plan = run_plan(spec, scenes);
  ASSERT_EQ(plan.rows.size(), 4u);
  EXPECT_EQ(plan.rows[0].source, "");
  EXPECT_EQ(plan.rows[0].settings, "");
  EXPECT_EQ(plan.rows[1].source, "recorded");
  EXPECT_EQ(plan.rows[2].source, "weights " + file_fingerprint(weights));
  EXPECT_EQ(settings::parse_settings_text(plan.rows[2].settings, {}), k4);
  EXPECT_EQ(plan.rows[3].source, "planner: my-planner --fast");
  EXPECT_EQ(plan.scenes, std::vector<std::string>{scenes[0].name});
  EXPECT_EQ(plan.scene_frames, std::vector<std::size_t>{scenes[0].frames.size()});
  EXPECT_EQ(plan.units(), 4u);
}

TEST(RunUnits, AShardEvaluatesOnlyItsUnits) {
  RunSpec spec;
  spec.rows = {{"constant velocity", RowKind::ConstantVelocity, 0, {}}};
  const std::vector<Scene> scenes{
      load_scene(GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json"),
      load_scene(GW_SOURCE_DIR + "/scenes/builtin/highway_cut_in.gwscene.json")};
  const RunOutcome first = run_units(spec, scenes, {0, 2}, nullptr);
  const RunOutcome second = run_units(spec, scenes, {1, 2}, nullptr);
  const RunOutcome all = run_units(spec, scenes, {}, nullptr);
  EXPECT_EQ(first.units_mine, 1u);
  EXPECT_EQ(second.units_mine, 1u);
  ASSERT_EQ(all.rows.size(), 1u);
  EXPECT_EQ(first.per_frame.size() + second.per_frame.size(), all.per_frame.size());
  EXPECT_EQ(first.per_frame.front().scene, scenes[0].name);
  EXPECT_EQ(second.per_frame.front().scene, scenes[1].name);
}

}  // namespace

}  // namespace gw::eval
