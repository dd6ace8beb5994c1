// The Sweep panel's last sweep per scene and weight file, kept across runs of the window.

#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "../support/source_dir.hpp"
#include "gw/debug/frame_planner.hpp"
#include "gw/eval/report.hpp"
#include "gw/load_error.hpp"
#include "gw/scene_io.hpp"
#include "gw/settings/settings_io.hpp"
#include "sweep_store.hpp"

namespace gw::viewer {

TEST(SweepStore, KeepsASweepAcrossRunsPerSceneAndModel) {
  const auto dir =
      (std::filesystem::temp_directory_path() / ("gw_sweep_store_" + std::to_string(::getpid())))
          .string();
  eval::SweepRequest r;
  r.scenes = {load_scene(GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json")};
  r.weights =
      model::ModelWeights::load(GW_SOURCE_DIR + "/tests/fixtures/head_small/weights.safetensors");
  r.base = r.weights->config.defaults;
  r.base.S = 3;  // settings not swept, kept exactly
  r.base.excluded = {4, 9};
  r.base.min_score = 0.04f;
  r.x_key = "tau";
  r.y_key = "K";
  r.x_values = {"6", "12"};
  r.y_values = {"1", "3"};
  KeptSweep k{
      nullptr, "tau", "K", "this scene", r.x_values, r.y_values, settings::settings_text(r.base)};
  const auto defaults = r.weights->config.defaults;
  eval::SweepRun run(std::move(r));
  while (!run.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  k.result = run.result();
  ASSERT_TRUE(k.result);
  save_sweep(dir, "a.gwscene.json", "w.safetensors", k);
  const auto back = load_sweep(dir, "a.gwscene.json", "w.safetensors", defaults);
  ASSERT_TRUE(back);
  EXPECT_EQ(eval::csv_table(back->result->rows), eval::csv_table(k.result->rows));
  EXPECT_EQ(back->result->points[3].label, "tau=12 K=3");
  EXPECT_EQ(back->result->points[3].settings.S, 3);
  EXPECT_EQ(back->result->points[3].settings.excluded, (std::set<std::int64_t>{4, 9}));
  EXPECT_EQ(back->result->points[3].settings.min_score, 0.04f);
  EXPECT_EQ(back->result->points[3].settings.K, 3);
  EXPECT_EQ(back->result->frames.size(), k.result->frames.size());
  EXPECT_EQ(back->result->defaults.l2[0], k.result->defaults.l2[0]);
  EXPECT_FALSE(load_sweep(dir, "b.gwscene.json", "w.safetensors", defaults));
  EXPECT_FALSE(load_sweep("", "a.gwscene.json", "w.safetensors", defaults));
  // A count no int holds (converting it was undefined behaviour) is refused, naming the file.
  for (const auto& e : std::filesystem::directory_iterator(dir + "/sweeps")) {
    std::ifstream in(e.path());
    nlohmann::json j = nlohmann::json::parse(in);
    j["rows"][0]["scenes"] = 1e308;
    std::ofstream(e.path()) << j.dump();
    try {
      load_sweep(dir, "a.gwscene.json", "w.safetensors", defaults);
      ADD_FAILURE() << "no error for scenes 1e308";
    } catch (const LoadError& err) {
      EXPECT_EQ(std::string(err.what()),
                e.path().string() + ": not a kept sweep: scenes: expected an integer that fits");
    }
  }
  // A damaged file is an error naming it, not a crash or a silent wrong picture.
  for (const auto& e : std::filesystem::directory_iterator(dir + "/sweeps"))
    std::ofstream(e.path()) << "{\"format\": \"gwdebug sweep\", \"scene\": 1}";
  EXPECT_THROW(load_sweep(dir, "a.gwscene.json", "w.safetensors", defaults), LoadError);
  std::filesystem::remove_all(dir);
}

}  // namespace gw::viewer
