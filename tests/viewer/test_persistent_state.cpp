#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "persistent_state.hpp"

namespace gw::viewer {

TEST(PersistentState, RoundTripsViewChoicesAndParameters) {
  ViewState v;
  v.camera.mode = Camera::Mode::Chase;
  v.camera.pixels_per_metre = 14.5f;
  v.show_edges = false;
  v.modes_of_all_agents = true;
  v.failure_metric = 2;
  model::InferenceSettings s;
  s.K = 5;
  s.tau = 7.5f;
  s.S = 3;
  s.solver = model::Solver::Heun;
  s.strategy = model::NeighbourStrategy::Nearest;
  s.graph = model::GraphStructure::Full;
  s.min_score = 0.4f;
  const PersistentState back = from_json(to_json(v, "/models/w.safetensors", &s));
  EXPECT_EQ(back.view.camera.mode, Camera::Mode::Chase);
  EXPECT_FLOAT_EQ(back.view.camera.pixels_per_metre, 14.5f);
  EXPECT_FALSE(back.view.show_edges);
  EXPECT_TRUE(back.view.modes_of_all_agents);
  EXPECT_EQ(back.view.failure_metric, 2);
  EXPECT_EQ(back.model_path, "/models/w.safetensors");
  ASSERT_TRUE(back.settings({}));
  EXPECT_EQ(*back.settings({}), s);
}

TEST(PersistentState, StaleOrBrokenFilesGiveDefaults) {
  EXPECT_FALSE(from_json("not json").settings({}));
  EXPECT_FALSE(from_json("[1, 2]").settings({}));
  // The window keeps a copy of a file it could not read before replacing it on exit.
  EXPECT_FALSE(from_json("not json").readable);
  EXPECT_FALSE(from_json("[1, 2]").readable);
  EXPECT_FALSE(from_json(R"({"view": {}, "view": {}})").readable);
  EXPECT_TRUE(from_json("{}").readable);
  const PersistentState bad = from_json(
      R"({"view": {"pixels_per_metre": 9999, "edges": "yes", "failure_metric": 42},
          "parameters": {"K": 0, "tau": 8, "S": 2, "solver": "euler", "strategy": "radius",
                         "graph": "star"}})");
  EXPECT_FLOAT_EQ(bad.view.camera.pixels_per_metre, ViewState{}.camera.pixels_per_metre);
  EXPECT_TRUE(bad.view.show_edges);
  EXPECT_EQ(bad.view.failure_metric, 0);
  // A value a setting cannot take keeps the model's default; the valid ones come back.
  model::InferenceSettings defaults;
  defaults.K = 16;
  EXPECT_EQ(bad.settings(defaults)->K, 16);  // K = 0 is invalid
  EXPECT_FLOAT_EQ(bad.settings(defaults)->tau, 8);
  const PersistentState unknown_solver = from_json(
      R"({"parameters": {"K": 4, "tau": 8, "S": 2, "solver": "rk4", "strategy": "radius",
                         "graph": "star"}})");
  EXPECT_EQ(unknown_solver.settings(defaults)->solver, defaults.solver);
  EXPECT_EQ(unknown_solver.settings(defaults)->K, 4);
  const PersistentState weak = from_json(
      R"({"parameters": {"K": 4, "tau": 8, "S": 2, "solver": "euler", "strategy": "radius",
                         "graph": "star", "min_score": 7}})");
  EXPECT_EQ(weak.settings(defaults)->min_score, 0.0f);  // a min score beyond 1 is invalid
  // Numbers no field can hold fall back to the defaults (converting them was undefined).
  const PersistentState huge = from_json(
      R"({"view": {"pixels_per_metre": 1e308, "metrics_horizon": -1e308},
          "layout": {"scene": 1e308, "bottom": [1e308, 0.5, -1e308]},
          "parameters": {"K": 1e308, "tau": 8, "S": 2, "solver": "euler", "strategy": "radius",
                         "graph": "star"}})");
  EXPECT_FLOAT_EQ(huge.view.camera.pixels_per_metre, ViewState{}.camera.pixels_per_metre);
  EXPECT_EQ(huge.view.metrics_horizon, ViewState{}.metrics_horizon);
  EXPECT_EQ(huge.view.splits.scene, 0.0f);
  EXPECT_EQ(huge.view.splits.bottom[0], 0.0f);
  EXPECT_FLOAT_EQ(huge.view.splits.bottom[1], 0.5f);
  ASSERT_TRUE(huge.settings(defaults));
  EXPECT_EQ(huge.settings(defaults)->K, 16);
}

TEST(PersistentState, HiddenPanelsAreRemembered) {
  ViewState v;
  v.hidden_panels = {"compare", "bookmarks"};
  const PersistentState back = from_json(to_json(v, "", nullptr));
  EXPECT_EQ(back.view.hidden_panels, v.hidden_panels);
}

TEST(PersistentState, KeepsTheDraggedLayoutAndIgnoresBordersOutsideTheDisplay) {
  ViewState v;
  v.splits.scene = 0.55f;
  v.splits.bottom[1] = 0.62f;
  const PersistentState back = from_json(to_json(v, "", nullptr));
  EXPECT_EQ(back.view.splits, v.splits);
  const PersistentState bad = from_json(
      R"({"layout": {"scene": 1.5, "top": -0.2, "right": "x", "bottom": [0.3, 2, 0.9]}})");
  EXPECT_EQ(bad.view.splits.scene, 0);
  EXPECT_EQ(bad.view.splits.top, 0);
  EXPECT_EQ(bad.view.splits.right, 0);
  EXPECT_FLOAT_EQ(bad.view.splits.bottom[0], 0.3f);
  EXPECT_EQ(bad.view.splits.bottom[1], 0);
}

TEST(PersistentState, RecentFilesAreNewestFirstWithoutRepeatsAndKept) {
  ViewState v;
  for (int i = 0; i < 12; ++i) v.remember_file("/scenes/s" + std::to_string(i) + ".gwscene.json");
  v.remember_file("/scenes/s5.gwscene.json");  // opened again: moves to the top
  ASSERT_EQ(v.recent_files.size(), ViewState::kRecentFiles);
  EXPECT_EQ(v.recent_files[0], "/scenes/s5.gwscene.json");
  EXPECT_EQ(v.recent_files[1], "/scenes/s11.gwscene.json");
  EXPECT_EQ(std::count(v.recent_files.begin(), v.recent_files.end(), "/scenes/s5.gwscene.json"), 1);
  const PersistentState back = from_json(to_json(v, "", nullptr));
  EXPECT_EQ(back.view.recent_files, v.recent_files);
}

}  // namespace gw::viewer
