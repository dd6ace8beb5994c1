#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "../support/source_dir.hpp"
#include "gw/eval/report.hpp"
#include "gw/eval/sweep_run.hpp"
#include "gw/scene_io.hpp"

namespace gw::eval {

namespace {

SweepRequest request() {
  SweepRequest r;
  r.scenes = {load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json")};
  r.weights =
      model::ModelWeights::load(GW_SOURCE_DIR + "/tests/fixtures/head_small/weights.safetensors");
  r.base = r.weights->config.defaults;
  r.x_key = "tau";
  r.y_key = "K";
  r.x_values = {"6", "12"};
  r.y_values = {"1", "3", "8"};
  return r;
}

void wait(const SweepRun& run) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!run.finished() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

}  // namespace

TEST(SweepRun, CellsAreEvalGridRowsInItsOrder) {
  SweepRequest r = request();
  const std::vector<Scene> scenes = r.scenes;
  const auto weights = r.weights;
  SweepRun run(std::move(r));
  wait(run);
  ASSERT_TRUE(run.finished());
  ASSERT_EQ(run.error(), "");
  const auto result = run.result();
  ASSERT_TRUE(result);
  ASSERT_EQ(result->rows.size(), 6u);
  EXPECT_EQ(result->points[1].label, "tau=6 K=3");
  EXPECT_EQ(result->at(1, 2).method, "tau=12 K=8");
  EXPECT_DOUBLE_EQ(run.progress(), 1.0);
  // The same numbers as eval --grid's rows, and its CSV.
  std::vector<EvalRow> grid;
  for (const SweepPoint& p : expand_grid("tau=6,12 K=1,3,8", weights->config.defaults))
    grid.push_back(evaluate_model(scenes, weights, p.settings, p.label, 1));
  for (auto& g : grid) g.replan_ms = 0;
  std::vector<EvalRow> rows = result->rows;
  for (auto& g : rows) g.replan_ms = 0;
  EXPECT_EQ(csv_table(rows), csv_table(grid));
  const EvalRow defaults = evaluate_model(scenes, weights, weights->config.defaults, "defaults", 1);
  EXPECT_EQ(result->defaults.l2[1], defaults.l2[1]);
  EXPECT_EQ(result->frames.size(), 7u * 40u);
}

TEST(SweepRun, CancelStopsWithoutAResult) {
  SweepRequest r = request();
  r.x_values = {"4", "6", "8", "10", "12", "16"};
  r.y_values = {"1", "2", "3", "4", "8", "16"};
  SweepRun run(std::move(r));
  run.cancel();
  wait(run);
  EXPECT_TRUE(run.finished());
  EXPECT_FALSE(run.result());
  EXPECT_EQ(run.error(), "");
}

TEST(SweepRun, BadAxesAreRefusedBeforeAnyWork) {
  SweepRequest r = request();
  r.y_values = {"x"};
  EXPECT_THROW(SweepRun{std::move(r)}, std::invalid_argument);
  SweepRequest same = request();
  same.y_key = "tau";
  EXPECT_THROW(SweepRun{std::move(same)}, std::invalid_argument);
}

}  // namespace gw::eval
