#include <gtest/gtest.h>

#include <functional>

#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"
#include "gw/scene_io.hpp"

namespace gw {

namespace {

using json = nlohmann::json;

json valid_json() {
  return json::parse(scene_to_json(test::small_scene(), ""));
}

// A valid version-2 road map on top: an area, two lanes one after the other, the route.
void add_road(json& j) {
  j["version"] = 2;
  j["drivable_area"] = {{{"id", 0}, {"kind", "road"}, {"polygon", {{0, -2}, {40, -2}, {40, 2}}}}};
  j["lanes"] = {{{"id", 10000}, {"centerline", {{0, 0}, {20, 0}}}, {"successors", {10001}}},
                {{"id", 10001}, {"centerline", {{20, 0}, {40, 0}}}, {"predecessors", {10000}}}};
  j["route"] = {10000, 10001};
}

template <class Edit>
std::function<void(json&)> road_with(Edit edit) {
  return [edit](json& j) {
    add_road(j);
    edit(j);
  };
}

struct JsonCase {
  const char* name;
  std::function<void(json&)> mutate;
  const char* field;
  const char* message;
};

}  // namespace

class SceneJsonInvalid : public ::testing::TestWithParam<JsonCase> {};

TEST_P(SceneJsonInvalid, IsRejectedNamingTheFileAndField) {
  json j = valid_json();
  GetParam().mutate(j);
  std::string text = j.dump();
  if (const auto at = text.find("\"DUPLICATE_ME\":1"); at != std::string::npos) {
    text.replace(at, 16, "\"id\":9");
  }
  test::expect_load_error([&] { parse_scene_json(text, "bad.gwscene.json"); }, GetParam().field,
                          GetParam().message);
  try {
    parse_scene_json(text, "bad.gwscene.json");
  } catch (const LoadError& e) {
    // A missing tensor part is named by its own path; everything else by the scene's.
    if (std::string(GetParam().name) != "tensors_missing") {
      EXPECT_EQ(e.file(), "bad.gwscene.json");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneJsonInvalid,
    ::testing::Values(
        JsonCase{"missing_field", [](json& j) { j["frames"][0]["ego"].erase("pose"); },
                 "frames[0].ego.pose", "missing"},
        JsonCase{"mistyped_id", [](json& j) { j["frames"][1]["agents"][0]["id"] = "7"; },
                 "frames[1].agents[0].id", "expected an integer, found a string"},
        JsonCase{"mistyped_array", [](json& j) { j["frames"] = 3; }, "frames", "expected an array"},
        JsonCase{"name_longer_than_a_file_name_allows",
                 [](json& j) { j["name"] = std::string(201, 'n'); }, "name",
                 "expected at most 200 bytes, found 201"},
        JsonCase{"unknown_version", [](json& j) { j["version"] = 3; }, "version",
                 "unsupported version 3"},
        JsonCase{"wrong_format", [](json& j) { j["format"] = "other"; }, "format",
                 "expected \"gwscene\""},
        JsonCase{"timestamps_not_increasing", [](json& j) { j["frames"][1]["timestamp"] = 0.0; },
                 "frames[1].timestamp", "must increase"},
        JsonCase{"timestamp_off_period", [](json& j) { j["frames"][1]["timestamp"] = 0.9; },
                 "frames[1].timestamp", "expected one period"},
        JsonCase{"duplicate_track_id", [](json& j) { j["frames"][0]["agents"][1]["id"] = 7; },
                 "frames[0].agents[1].id", "duplicate track id 7"},
        JsonCase{"unknown_class", [](json& j) { j["frames"][0]["agents"][0]["class"] = "tank"; },
                 "frames[0].agents[0].class", "unknown class 'tank'"},
        JsonCase{"unknown_command", [](json& j) { j["frames"][0]["command"] = "up"; },
                 "frames[0].command", "unknown command"},
        JsonCase{"unknown_map_type", [](json& j) { j["map"][0]["type"] = "river"; }, "map[0].type",
                 "unknown map element type"},
        JsonCase{"future_too_long",
                 [](json& j) {
                   j["frames"][0]["ego"]["future"] =
                       json::array({{1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}});
                 },
                 "frames[0].ego.future", "more than future_steps = 3"},
        JsonCase{"pose_arity",
                 [](json& j) {
                   j["frames"][0]["agents"][0]["pose"] = json::array({1, 2});
                 },
                 "frames[0].agents[0].pose", "expected a pose [x, y, yaw]"},
        JsonCase{"pose_element_type",
                 [](json& j) { j["frames"][0]["agents"][0]["pose"][2] = true; },
                 "frames[0].agents[0].pose[2]", "expected a number"},
        JsonCase{"negative_size", [](json& j) { j["frames"][0]["agents"][0]["size"][0] = -1; },
                 "frames[0].agents[0].size", "expected length and width"},
        JsonCase{"crosswalk_two_points",
                 [](json& j) {
                   j["map"][3]["points"] = json::array({{0, 0}, {1, 1}});
                 },
                 "map[3].points", "at least 3 points"},
        JsonCase{"duplicate_map_id", [](json& j) { j["map"][1]["id"] = 0; }, "map[1].id",
                 "duplicate map element id"},
        JsonCase{"score_out_of_range", [](json& j) { j["frames"][0]["agents"][1]["score"] = 1.5; },
                 "frames[0].agents[1].score", "in [0, 1]"},
        JsonCase{"zero_period", [](json& j) { j["period"] = 0; }, "period", "in (0, 10]"},
        JsonCase{"signal_unknown_state",
                 [](json& j) { j["frames"][0]["signals"][0]["state"] = "blue"; },
                 "frames[0].signals[0].state", "unknown signal state 'blue'"},
        // The road map of version 2 (docs/scene-format.md, "Road map").
        JsonCase{"road_in_version_1", road_with([](json& j) { j["version"] = 1; }), "version",
                 "version 1 has no drivable_area, lanes or route (write version 2)"},
        JsonCase{"area_kind_unknown",
                 road_with([](json& j) { j["drivable_area"][0]["kind"] = "field"; }),
                 "drivable_area[0].kind",
                 "unknown kind 'field' (expected road, intersection or car_park)"},
        JsonCase{"area_two_points",
                 road_with([](json& j) { j["drivable_area"][0]["polygon"].erase(2); }),
                 "drivable_area[0].polygon", "expected at least 3 points for a polygon, found 2"},
        JsonCase{"area_id_twice",
                 road_with([](json& j) { j["drivable_area"].push_back(j["drivable_area"][0]); }),
                 "drivable_area[1].id", "duplicate drivable area id 0"},
        JsonCase{"lane_id_twice", road_with([](json& j) { j["lanes"][1]["id"] = 10000; }),
                 "lanes[1].id", "duplicate lane id 10000"},
        JsonCase{"lane_id_of_a_map_element", road_with([](json& j) { j["lanes"][0]["id"] = 4; }),
                 "lanes[0].id", "lane id 4 is also a map element's"},
        JsonCase{"lane_one_point", road_with([](json& j) { j["lanes"][0]["centerline"].erase(1); }),
                 "lanes[0].centerline", "expected at least 2 points for a centerline, found 1"},
        JsonCase{"lane_speed_limit_negative",
                 road_with([](json& j) { j["lanes"][0]["speed_limit"] = -3; }),
                 "lanes[0].speed_limit", "expected a speed limit in (0, 1000] m/s, found -3"},
        JsonCase{"lane_successor_missing",
                 road_with([](json& j) { j["lanes"][0]["successors"][0] = 777; }),
                 "lanes[0].successors[0]", "no lane has id 777"},
        JsonCase{"lane_neighbour_missing",
                 road_with([](json& j) {
                   j["lanes"][0]["left_neighbour"] = {{"id", 5555}, {"same_direction", false}};
                 }),
                 "lanes[0].left_neighbour.id", "no lane has id 5555"},
        JsonCase{"route_lane_missing", road_with([](json& j) { j["route"][1] = 42; }),
                 "route[1]", "no lane has id 42"},
        JsonCase{"signal_no_such_map_element",
                 [](json& j) { j["frames"][1]["signals"][0]["map_id"] = 99; },
                 "frames[1].signals[0].map_id", "no map element or lane has id 99"},
        JsonCase{"signal_on_a_crosswalk",
                 [](json& j) { j["frames"][0]["signals"][0]["map_id"] = 3; },
                 "frames[0].signals[0].map_id", "map element 3 is a crosswalk"},
        JsonCase{"signal_twice",
                 [](json& j) {
                   j["frames"][0]["signals"].push_back({{"map_id", 4}, {"state", "green"}});
                 },
                 "frames[0].signals[1].map_id", "has two signals in this frame"},
        JsonCase{"signal_map_id_mistyped",
                 [](json& j) { j["frames"][0]["signals"][0]["map_id"] = 4.5; },
                 "frames[0].signals[0].map_id", "expected an integer"},
        JsonCase{"signals_not_a_list", [](json& j) { j["frames"][0]["signals"] = "red"; },
                 "frames[0].signals", "expected an array"},
        JsonCase{"no_frames", [](json& j) { j["frames"] = json::array(); }, "frames",
                 "at least one frame"},
        JsonCase{"top_level_array", [](json& j) { j = json::array({1}); }, "", "top level"},
        JsonCase{"tensors_path_escape", [](json& j) { j["tensors"] = "../x.safetensors"; },
                 "tensors", "file name beside the scene"},
        JsonCase{"tensors_missing", [](json& j) { j["tensors"] = "absent.safetensors"; }, "",
                 "cannot open"},
        JsonCase{"agent_not_object", [](json& j) { j["frames"][0]["agents"][0] = 5; },
                 "frames[0].agents[0]", "expected an object"},
        // Numbers within their bounds (docs/scene-format.md): a map point at 2^62 m would make the
        // renderer walk a dashed line for ever.
        JsonCase{"map_point_far_away", [](json& j) { j["map"][1]["points"][1][1] = 4.6e18; },
                 "map[1].points[1].y", "expected a coordinate (m) within +-1e+07, found 4.6e+18"},
        JsonCase{"agent_far_away", [](json& j) { j["frames"][1]["agents"][0]["pose"][0] = 1e300; },
                 "frames[1].agents[0].pose.x", "within +-1e+07"},
        JsonCase{"ego_future_far_away",
                 [](json& j) { j["frames"][0]["ego"]["future"][0][1] = -2e7; },
                 "frames[0].ego.future[0].y", "within +-1e+07"},
        JsonCase{"speed_absurd", [](json& j) { j["frames"][0]["agents"][1]["velocity"][1] = 3e8; },
                 "frames[0].agents[1].vy", "a speed (m/s) within +-1000"},
        JsonCase{"duplicate_key",
                 [](json& j) {
                   // nlohmann keeps one value per key; the duplicate is made in the text below.
                   j["frames"][0]["agents"][0]["DUPLICATE_ME"] = 1;
                 },
                 "frames[0].agents[0]", "key 'id' appears twice"}),
    [](const auto& info) { return info.param.name; });

TEST(SceneJson, NonFiniteNumbersAreRejected) {
  std::string text = scene_to_json(test::small_scene(), "");
  const std::string key = "\"period\": 0.5";
  ASSERT_NE(text.find(key), std::string::npos);
  std::string overflow = text;
  overflow.replace(overflow.find(key), key.size(), "\"period\": 1e999");
  test::expect_load_error([&] { parse_scene_json(overflow, "inf.gwscene.json"); }, "",
                          "number overflow");
  std::string nan = text;
  nan.replace(nan.find(key), key.size(), "\"period\": NaN");
  test::expect_load_error([&] { parse_scene_json(nan, "nan.gwscene.json"); }, "", "not valid JSON");
}

TEST(SceneJson, TruncatedTextIsAnError) {
  const std::string text = scene_to_json(test::small_scene(), "");
  for (std::size_t n :
       {std::size_t{0}, std::size_t{1}, text.size() / 3, text.size() / 2, text.size() - 3}) {
    EXPECT_THROW(parse_scene_json(text.substr(0, n), "cut.gwscene.json"), LoadError) << n;
  }
}

// ---- the tensor part ------------------------------------------------------------------------

namespace {

struct TensorCase {
  const char* name;
  std::function<void(SafeTensorsWriter&)> fill;
  const char* field;
  const char* message;
};

std::vector<float> zeros(std::size_t n) {
  return std::vector<float>(n, 0.0f);
}

}  // namespace

class SceneTensorsInvalid : public ::testing::TestWithParam<TensorCase> {};

TEST_P(SceneTensorsInvalid, IsRejectedNamingTheTensor) {
  test::TempDir dir;
  const Scene s = test::small_scene();
  SafeTensorsWriter w;
  GetParam().fill(w);
  w.write(dir.file("bad.gwscene.safetensors"));
  test::write_file(dir.file("bad.gwscene.json"), scene_to_json(s, "bad.gwscene.safetensors"));
  test::expect_load_error([&] { load_scene(dir.file("bad.gwscene.json")); }, GetParam().field,
                          GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneTensorsInvalid,
    ::testing::Values(
        TensorCase{"rows_do_not_match_agents",
                   [](SafeTensorsWriter& w) {
                     w.add("frames.0.instance_features", DType::F32, {3, 8}, zeros(24));
                   },
                   "tensor 'frames.0.instance_features'",
                   "with N = 2 agents of frame 0, found [3, 8]"},
        TensorCase{"inconsistent_channels",
                   [](SafeTensorsWriter& w) {
                     w.add("frames.0.instance_features", DType::F32, {2, 8}, zeros(16));
                     w.add("frames.1.instance_features", DType::F32, {2, 16}, zeros(32));
                   },
                   "tensor 'frames.1.instance_features'",
                   "C = 16 but tensor 'frames.0.instance_features' has C = 8"},
        TensorCase{"wrong_rank",
                   [](SafeTensorsWriter& w) {
                     w.add("frames.0.motion_queries", DType::F32, {2, 8}, zeros(16));
                   },
                   "tensor 'frames.0.motion_queries'", "expected shape [N, M, C]"},
        TensorCase{"unknown_kind",
                   [](SafeTensorsWriter& w) { w.add("frames.0.bogus", DType::F32, {1}, zeros(1)); },
                   "tensor 'frames.0.bogus'", "unknown per-frame tensor"},
        TensorCase{
            "frame_out_of_range",
            [](SafeTensorsWriter& w) { w.add("frames.5.ego_feature", DType::F32, {4}, zeros(4)); },
            "tensor 'frames.5.ego_feature'", "frame index 5 but the scene has 2 frames"},
        TensorCase{"unknown_name",
                   [](SafeTensorsWriter& w) { w.add("weights", DType::F32, {1}, zeros(1)); },
                   "tensor 'weights'", "unknown tensor name"},
        TensorCase{"nan_value",
                   [](SafeTensorsWriter& w) {
                     w.add("frames.1.recorded.alpha", DType::F16, {2, 2},
                           std::vector<float>{0, 0, std::numeric_limits<float>::quiet_NaN(), 0});
                   },
                   "tensor 'frames.1.recorded.alpha'", "element 2 is NaN"},
        TensorCase{"plan_last_dim",
                   [](SafeTensorsWriter& w) {
                     w.add("frames.0.recorded.plan", DType::F32, {6, 12, 3}, zeros(216));
                   },
                   "tensor 'frames.0.recorded.plan'", "expected shape [M_ego, T, 2]"}),
    [](const auto& info) { return info.param.name; });

TEST(SceneTensors, ExtraTensorsAreAllowed) {
  test::TempDir dir;
  SafeTensorsWriter w;
  w.add("extra.anything", DType::F32, {3}, zeros(3));
  w.write(dir.file("ok.gwscene.safetensors"));
  test::write_file(dir.file("ok.gwscene.json"),
                   scene_to_json(test::small_scene(), "ok.gwscene.safetensors"));
  EXPECT_NO_THROW(load_scene(dir.file("ok.gwscene.json")));
}

TEST(SceneTensors, TruncatedTensorFileIsAnError) {
  test::TempDir dir;
  SafeTensorsWriter w;
  w.add("frames.0.instance_features", DType::F32, {2, 8}, zeros(16));
  w.write(dir.file("t.gwscene.safetensors"));
  std::string bytes = test::read_file(dir.file("t.gwscene.safetensors"));
  test::write_file(dir.file("t.gwscene.safetensors"), bytes.substr(0, bytes.size() - 5));
  test::write_file(dir.file("t.gwscene.json"),
                   scene_to_json(test::small_scene(), "t.gwscene.safetensors"));
  test::expect_load_error([&] { load_scene(dir.file("t.gwscene.json")); },
                          "tensor 'frames.0.instance_features'", "truncated");
}

}  // namespace gw
