// An evaluation's per-frame results in the failure finder: which row it shows first, where it
// finds the scenes, and what a click on a row does to the session (scene, frame, settings).

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "../support/source_dir.hpp"
#include "eval_results.hpp"
#include "file_actions.hpp"
#include "gw/debug/frame_planner.hpp"
#include "gw/eval/per_frame_csv.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::viewer {

namespace {

eval::FrameResult result(const std::string& method, const std::string& scene, std::size_t frame,
                         double collision, int mode) {
  eval::FrameResult r;
  r.method = method;
  r.scene = scene;
  r.frame = frame;
  eval::HorizonScores s;
  s.l2.fill(1.0);
  s.collision.fill(collision);
  r.scores = s;
  r.chosen_mode = mode;
  return r;
}

}  // namespace

TEST(EvalResults, ShowsTheFirstPlannedRowAndRanksItsCollisions) {
  auto r = EvalResults::of(
      "x",
      {result("constant velocity", "a", 0, 0.5, -1), result("GraphWorld", "a", 0, 0.25, 2),
       result("GraphWorld", "b", 3, 0.75, 1)},
      "");
  EXPECT_EQ(r->methods()[static_cast<std::size_t>(r->method)], "GraphWorld");
  EXPECT_EQ(r->horizon_s, 6);
  const auto& ranked = r->ranked();
  ASSERT_EQ(ranked.size(), 2u);
  EXPECT_EQ(r->results()[ranked[0].index].scene, "b");
}

TEST(EvalResults, AClickOpensTheSceneAtTheFrameWithTheRowsSettings) {
  const std::string builtin = GW_SOURCE_DIR + "/scenes/builtin";
  debug::Session s;
  ViewState v;
  HostLink h;
  ASSERT_TRUE(open_scene_file(s, v, h, builtin + "/highway_merge.gwscene.json"));
  s.open_model(GW_SOURCE_DIR + "/tests/fixtures/head_small/weights.safetensors");
  model::InferenceSettings wanted = s.default_settings();
  wanted.K = 1;
  wanted.tau = 6;
  eval::FrameResult hit = result("tau=6 K=1", "urban_stop_and_go", 31, 0.5, 2);
  hit.settings = settings::settings_text(wanted);
  // Written to a folder without the scenes: they are found beside the open scene.
  const auto dir =
      std::filesystem::temp_directory_path() / ("gw_eval_results_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "per_frame.csv").string();
  std::ofstream(csv) << eval::per_frame_csv({hit, result("tau=6 K=1", "nowhere", 0, 0.5, 2)});
  v.eval_results = EvalResults::load(csv);
  v.eval_results->pending_jump = 0;
  apply_result_jump(s, v, h);
  EXPECT_EQ(s.scene().name, "urban_stop_and_go");
  EXPECT_EQ(s.frame(), 31u);
  EXPECT_EQ(s.settings(), wanted);
  EXPECT_NE(h.status.find("the row's settings applied"), std::string::npos) << h.status;
  ASSERT_TRUE(s.undo());  // one undoable step
  EXPECT_EQ(s.settings(), s.default_settings());
  // A scene no folder has: the session stays, the status says where it looked.
  v.eval_results->pending_jump = 1;
  apply_result_jump(s, v, h);
  EXPECT_EQ(s.scene().name, "urban_stop_and_go");
  EXPECT_NE(h.status.find("error: nowhere.gwscene.json is in neither"), std::string::npos)
      << h.status;
  std::filesystem::remove_all(dir);
}

TEST(EvalResults, ABadFileIsOneLineNamingItsLine) {
  ViewState v;
  HostLink h;
  const std::string path = GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json";
  EXPECT_FALSE(open_results_file(v, h, path));
  EXPECT_EQ(h.status.find("error: " + path + ": line 1: not a per-frame file"), 0u) << h.status;
  EXPECT_FALSE(v.eval_results);
  // The column names and no line: nothing to rank is said, not shown as an empty tab.
  const auto empty = std::filesystem::temp_directory_path() /
                     ("gw_eval_results_empty_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(empty) << eval::per_frame_csv({});
  EXPECT_FALSE(open_results_file(v, h, empty.string()));
  EXPECT_EQ(h.status, "error: " + empty.string() + ": no results in this file");
  std::filesystem::remove(empty);
}

}  // namespace gw::viewer
