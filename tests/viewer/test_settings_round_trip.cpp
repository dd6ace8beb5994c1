// Every setting of the settings table through every format it travels in: a setting that one
// format forgets (or rounds) fails here, by name.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "../support/source_dir.hpp"
#include "gw/debug/bookmarks.hpp"
#include "gw/debug/settings_history.hpp"
#include "gw/eval/per_frame_csv.hpp"
#include "gw/eval/run_store.hpp"
#include "gw/eval/sweep_grid.hpp"
#include "gw/model/model_inputs.hpp"
#include "gw/planner/planner_protocol.hpp"
#include "gw/safetensors.hpp"
#include "gw/scene_io.hpp"
#include "gw/settings/settings_io.hpp"
#include "inference_options.hpp"
#include "persistent_state.hpp"

namespace gw {

namespace {

using model::InferenceSettings;
namespace fs = std::filesystem;

// A valid value of the field other than its default, that a rounding format would change
// (tau 62.746..., not 62.7).
template <typename T>
T other_value(const settings::Field<T>& field) {
  const InferenceSettings defaults;
  const T& d = defaults.*field.member;
  const settings::SettingInfo& info = field.info;
  if constexpr (std::is_same_v<T, bool>) {
    return !d;
  } else if constexpr (std::is_same_v<T, float>) {
    return static_cast<float>(info.min + (info.max - info.min) * 0.3137);
  } else if constexpr (std::is_integral_v<T>) {
    const T v = static_cast<T>(info.min + (info.max - info.min) / 3);
    return v == d ? static_cast<T>(v + 1) : v;
  } else if constexpr (std::is_enum_v<T>) {
    return static_cast<T>((static_cast<std::size_t>(d) + 1) % info.values.size());
  } else {
    return T{4, 21, -3};
  }
}

// Every field at a value other than its default, so a format that drops a field shows.
InferenceSettings all_changed() {
  InferenceSettings s;
  settings::for_each_setting([&](auto field) { s.*field.member = other_value(field); });
  return s;
}

// Settings that differ from the defaults in the one field `name`.
std::vector<std::pair<std::string, InferenceSettings>> one_field_each() {
  std::vector<std::pair<std::string, InferenceSettings>> out;
  settings::for_each_setting([&](auto field) {
    InferenceSettings s;
    s.*field.member = other_value(field);
    out.emplace_back(std::string(field.info.name), s);
  });
  return out;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("gw_settings_round_trip_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SettingsRoundTrip, EveryFieldDiffersFromItsDefaultInTheProbe) {
  const InferenceSettings s = all_changed(), d;
  EXPECT_TRUE(s.problem().empty()) << s.problem();
  settings::for_each_setting(
      [&](auto field) { EXPECT_FALSE(s.*field.member == d.*field.member) << field.info.name; });
}

TEST(SettingsRoundTrip, SettingsTextKeepsEveryFieldExactly) {
  const InferenceSettings s = all_changed();
  EXPECT_EQ(settings::parse_settings_text(settings::settings_text(s), {}), s)
      << settings::settings_text(s);
  for (const auto& [name, one] : one_field_each())
    EXPECT_EQ(settings::parse_settings_text(settings::settings_text(one), {}), one) << name;
}

TEST(SettingsRoundTrip, RadiusAndExclusionsSurviveTheFilesExactly) {
  InferenceSettings s;
  s.tau = 7.25f;
  s.excluded = {14, 21};
  InferenceSettings tiny;
  tiny.tau = 0.04f;
  for (const InferenceSettings& x : {s, tiny, all_changed()}) {
    // A per-frame CSV line.
    eval::FrameResult r;
    r.method = "GraphWorld";
    r.settings = settings::settings_text(x);
    r.scene = "scene";
    const auto back = eval::read_per_frame_csv(eval::per_frame_csv({r}), "f.csv");
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(settings::parse_settings_text(back[0].settings, {}), x) << back[0].settings;
    // run.json.
    const fs::path dir = scratch("run");
    eval::RunPlan plan;
    plan.rows.push_back({"GraphWorld", settings::settings_text(x), "weights 0"});
    plan.scenes = {"scene"};
    plan.scene_frames = {1};
    plan.period = 0.5;
    eval::RunStore::open(dir.string(), plan);
    const eval::RunStore read = eval::RunStore::read(dir.string());
    EXPECT_EQ(settings::parse_settings_text(read.plan().rows[0].settings, {}), x);
    // A bookmark.
    const std::string marks = (dir / "b.bookmarks.json").string();
    debug::save_bookmarks(marks, {debug::Bookmark{3, x, 0.5f, "note"}});
    EXPECT_EQ(debug::load_bookmarks(marks).at(0).settings, x);
    // A kept sweep: its base settings (the ones not swept).
    EXPECT_EQ(eval::described_settings(settings::settings_text(x), {}), x);
  }
  EXPECT_EQ(settings::settings_text(s).find("7.25") != std::string::npos, true);
  EXPECT_EQ(settings::settings_text(tiny).find("\"tau\":0.04") != std::string::npos, true)
      << settings::settings_text(tiny);
}

TEST(SettingsRoundTrip, BookmarksKeepEveryField) {
  const fs::path dir = scratch("bookmarks");
  const std::string path = (dir / "s.bookmarks.json").string();
  for (const auto& [name, one] : one_field_each()) {
    debug::save_bookmarks(path, {debug::Bookmark{1, one, 1.0f, ""}});
    EXPECT_EQ(debug::load_bookmarks(path).at(0).settings, one) << name;
  }
}

TEST(SettingsRoundTrip, WindowStateKeepsEveryFieldButTheSceneExclusions) {
  for (auto [name, one] : one_field_each()) {
    const viewer::PersistentState back =
        viewer::from_json(viewer::to_json(viewer::ViewState{}, "w.safetensors", &one));
    // Exclusions name one scene's tracks: the window does not carry them to the next start.
    one.excluded.clear();
    ASSERT_TRUE(back.settings({})) << name;
    EXPECT_EQ(*back.settings({}), one) << name;
  }
}

TEST(SettingsRoundTrip, TheGridTakesEverySweepableField) {
  const InferenceSettings changed = all_changed();
  for (const settings::SettingInfo& info : settings::kSettings) {
    if (info.grid.empty()) continue;
    InferenceSettings want;
    settings::set_from_text(want, info, settings::value_text(changed, info));
    const std::string grid = std::string(info.grid) + "=" + settings::value_text(changed, info);
    const auto points = eval::expand_grid(grid, {});
    ASSERT_EQ(points.size(), 1u) << grid;
    EXPECT_EQ(points[0].settings, want) << grid;
    EXPECT_FALSE(points[0].settings == InferenceSettings{}) << grid;
  }
}

TEST(SettingsRoundTrip, TheUndoHistoryNamesEveryField) {
  for (const auto& [name, one] : one_field_each()) {
    EXPECT_NE(debug::describe_change({}, one), "") << name;
    debug::SettingsHistory h;
    h.record({}, one, false);
    ASSERT_TRUE(h.can_undo()) << name;
    EXPECT_EQ(*h.undo(one), InferenceSettings{}) << name;
  }
}

TEST(SettingsRoundTrip, TheCommandLineSetsEveryField) {
  const InferenceSettings changed = all_changed();
  std::vector<std::string> args;
  settings::for_each_setting([&](auto field) {
    using T = std::remove_cvref_t<decltype(changed.*field.member)>;
    ASSERT_FALSE(field.info.cli.empty()) << field.info.name << " has no command-line option";
    args.emplace_back(field.info.cli);
    if constexpr (!std::is_same_v<T, bool>)
      args.push_back(settings::value_text(changed, field.info));
  });
  CLI::App app("test");
  app::InferenceOptions o;
  o.add_to(app);
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector last argument first
  app.parse(args);
  EXPECT_EQ(o.resolve({}), changed);
  EXPECT_TRUE(o.any_given());
}

// The protocol's metadata for `s`, read back as the C++ side writes it.
TEST(SettingsRoundTrip, ThePlannerRequestCarriesEveryField) {
  const Scene scene = load_scene(GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json");
  const model::ModelInputs in = model::build_model_inputs(scene, 5, model::Architecture{});
  const InferenceSettings s = all_changed();
  const std::string bytes = planner::plan_request(1, scene, 5, in, s, 0.5f);
  const fs::path dir = scratch("protocol");
  const fs::path request = dir / "request.safetensors";
  { std::ofstream(request, std::ios::binary) << bytes; }
  const auto file = SafeTensorsFile::open(request.string());
  InferenceSettings back;
  for (const settings::SettingInfo& info : settings::kSettings) {
    const auto it = file.metadata().find(std::string(info.name));
    ASSERT_NE(it, file.metadata().end()) << info.name;
    settings::set_from_text(back, info, it->second);
  }
  EXPECT_EQ(back, s);

  // The Python SDK reads the same schema: its PlanRequest.settings must equal ours.
  const char* python = std::getenv("GW_PYTHON");
  if (!python) GTEST_SKIP() << "GW_PYTHON is not set";
  const fs::path out = dir / "settings.json";
  const std::string command =
      "PYTHONPATH=" + GW_SOURCE_DIR + "/python " + python + " -c \"" +
      "import json, sys; from gwscene.planner_server import read_message, PlanRequest; "
      "t, m = read_message(open(sys.argv[1], 'rb')); s = PlanRequest(t, m).settings; "
      "s['excluded'] = sorted(s['excluded']); s.pop('flow_t'); "
      "json.dump(s, open(sys.argv[2], 'w'))\" " +
      request.string() + " " + out.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in_file(out);
  const nlohmann::json python_settings = nlohmann::json::parse(in_file);
  EXPECT_EQ(settings::from_json(python_settings, {}), s) << python_settings.dump();
}

}  // namespace

}  // namespace gw
