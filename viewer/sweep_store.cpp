#include "sweep_store.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gw/eval/per_frame_csv.hpp"
#include "gw/fnv1a.hpp"
#include "gw/input_file.hpp"
#include "gw/json_input.hpp"
#include "gw/load_error.hpp"
#include "gw/output_file.hpp"

namespace gw::viewer {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
constexpr std::size_t kMaxKeptFrames = 20000;

std::string path_of(const std::string& dir, const std::string& scene, const std::string& model) {
  return (fs::path(dir) / "sweeps" / (fnv1a_hex(scene + '\n' + model) + ".json")).string();
}

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json row_json(const eval::EvalRow& r) {
  Json l2 = Json::array(), col = Json::array(), moving = Json::array(), fixed = Json::array();
  for (std::size_t h = 0; h < 6; ++h) {
    l2.push_back(number(r.l2[h]));
    col.push_back(number(r.collision[h]));
    moving.push_back(number(r.collision_moving[h]));
    fixed.push_back(number(r.collision_static[h]));
  }
  return {{"method", r.method},
          {"scenes", r.scenes},
          {"frames", r.frames},
          {"l2", l2},
          {"collision", col},
          {"collision_moving", moving},
          {"collision_static", fixed},
          {"l2_avg", number(r.l2_avg)},
          {"col_avg", number(r.collision_avg)},
          {"col_moving_avg", number(r.collision_moving_avg)},
          {"col_static_avg", number(r.collision_static_avg)},
          {"replan_ms", number(r.replan_ms)}};
}

double read_number(const Json& v) {
  return v.is_number() ? v.get<double>() : std::nan("");
}

eval::EvalRow row_of(const Json& j) {
  eval::EvalRow r;
  r.method = j.at("method").get<std::string>();
  const auto count = [&](const char* key) {
    if (const auto n = json_number_as<int>(j.at(key))) return *n;
    throw std::invalid_argument(std::string(key) + ": expected an integer that fits");
  };
  r.scenes = count("scenes");
  r.frames = count("frames");
  // Sweeps kept before the split by what was hit have no moving/static columns: NaN.
  const Json none = Json::array({nullptr, nullptr, nullptr, nullptr, nullptr, nullptr});
  const Json& moving = j.contains("collision_moving") ? j.at("collision_moving") : none;
  const Json& fixed = j.contains("collision_static") ? j.at("collision_static") : none;
  for (std::size_t h = 0; h < 6; ++h) {
    r.l2[h] = read_number(j.at("l2").at(h));
    r.collision[h] = read_number(j.at("collision").at(h));
    r.collision_moving[h] = read_number(moving.at(h));
    r.collision_static[h] = read_number(fixed.at(h));
  }
  r.l2_avg = read_number(j.at("l2_avg"));
  r.collision_avg = read_number(j.at("col_avg"));
  r.collision_moving_avg = read_number(j.value("col_moving_avg", Json(nullptr)));
  r.collision_static_avg = read_number(j.value("col_static_avg", Json(nullptr)));
  r.replan_ms = read_number(j.at("replan_ms"));
  return r;
}

std::string joined(const std::string& key, const std::vector<std::string>& values) {
  std::string out = key + "=";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + values[i];
  return out;
}

}  // namespace

void save_sweep(const std::string& dir, const std::string& scene_path,
                const std::string& model_path, const KeptSweep& k) {
  if (dir.empty() || !k.result) return;
  const eval::SweepResult& r = *k.result;
  Json j = {{"format", "gwdebug sweep"}, {"version", 1},
            {"scene", scene_path},       {"model", model_path},
            {"x_key", k.x_key},          {"y_key", k.y_key},
            {"x_values", k.x_values},    {"y_values", k.y_values},
            {"scope", k.scope},          {"base", k.base},
            {"seconds", r.seconds}};
  j["rows"] = Json::array();
  for (const eval::EvalRow& row : r.rows) j["rows"].push_back(row_json(row));
  j["defaults"] = row_json(r.defaults);
  j["frames"] = r.frames.size() <= kMaxKeptFrames ? eval::per_frame_csv(r.frames) : "";
  const std::string path = path_of(dir, scene_path, model_path);
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  write_file_atomically(path, j.dump() + "\n");
}

std::optional<KeptSweep> load_sweep(const std::string& dir, const std::string& scene_path,
                                    const std::string& model_path,
                                    const model::InferenceSettings& defaults) {
  if (dir.empty()) return std::nullopt;
  const std::string path = path_of(dir, scene_path, model_path);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const auto bytes = FileBytes::read(path, kMaxJsonFileBytes);
  const Json j = parse_json_input(bytes->text(), path);
  try {
    if (j.at("format").get<std::string>() != "gwdebug sweep")
      throw LoadError(path, "format", "expected 'gwdebug sweep'");
    if (j.at("scene").get<std::string>() != scene_path ||
        j.at("model").get<std::string>() != model_path)
      return std::nullopt;  // another scene's sweep under the same hash
    KeptSweep k;
    k.x_key = j.at("x_key").get<std::string>();
    k.y_key = j.at("y_key").get<std::string>();
    k.x_values = j.at("x_values").get<std::vector<std::string>>();
    k.y_values = j.at("y_values").get<std::vector<std::string>>();
    k.scope = j.at("scope").get<std::string>();
    k.base = j.at("base").get<std::string>();
    auto r = std::make_shared<eval::SweepResult>();
    r->points = eval::expand_grid(joined(k.x_key, k.x_values) + " " + joined(k.y_key, k.y_values),
                                  eval::described_settings(k.base, defaults));
    r->nx = k.x_values.size();
    r->ny = k.y_values.size();
    for (const Json& row : j.at("rows")) r->rows.push_back(row_of(row));
    if (r->rows.size() != r->points.size()) throw LoadError(path, "rows", "one per cell expected");
    r->defaults = row_of(j.at("defaults"));
    r->seconds = j.at("seconds").get<double>();
    const std::string frames = j.at("frames").get<std::string>();
    if (!frames.empty()) r->frames = eval::read_per_frame_csv(frames, path + " (frames)");
    k.result = r;
    return k;
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& e) {
    throw LoadError(path, "", std::string("not a kept sweep: ") + e.what());
  }
}

}  // namespace gw::viewer
