#include "gw/eval/run_store.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

#include "gw/eval/per_frame_csv.hpp"
#include "gw/fnv1a.hpp"
#include "gw/input_file.hpp"
#include "gw/json_input.hpp"
#include "gw/load_error.hpp"
#include "gw/output_file.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::eval {

namespace fs = std::filesystem;

namespace {

// Two rows' settings texts say the same settings: equal, or equal once read (a run.json written
// before the settings text was JSON says "K=8 tau=10.0 ...").
bool same_settings(const std::string& a, const std::string& b) {
  if (a == b) return true;
  if (a.empty() || b.empty()) return false;
  try {
    return settings::parse_settings_text(a, {}) == settings::parse_settings_text(b, {});
  } catch (const std::invalid_argument&) {
    return false;
  }
}

constexpr const char* kFormat = "gwdebug eval run";
// 2: unit files are named after what planned them (unit_key), so that no run finds another's.
constexpr int kVersion = 2;

// The same settings give the same text here, however the run.json wrote them.
std::string canonical_settings(const std::string& text) {
  if (text.empty()) return text;
  try {
    return settings::settings_words(settings::parse_settings_text(text, {}));
  } catch (const std::invalid_argument&) {
    return text;
  }
}

std::string in_quotes(const std::string& s) {
  return "'" + s + "'";
}

nlohmann::ordered_json plan_json(const RunPlan& p) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["period"] = p.period;
  if (!p.score.empty()) j["score"] = p.score;
  if (!p.closed_loop.empty()) j["closed_loop"] = p.closed_loop;
  j["rows"] = nlohmann::ordered_json::array();
  for (const RunRow& r : p.rows)
    j["rows"].push_back({{"label", r.label}, {"settings", r.settings}, {"source", r.source}});
  j["scenes"] = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < p.scenes.size(); ++k)
    j["scenes"].push_back({{"name", p.scenes[k]}, {"frames", p.scene_frames[k]}});
  return j;
}

}  // namespace

RunPlan parse_run_plan(std::string_view text, const std::string& path) {
  const nlohmann::json j = parse_json_input(text, path);
  auto field = [&](const nlohmann::json& o, const char* key, const std::string& where,
                   nlohmann::json::value_t type) -> const nlohmann::json& {
    if (!o.is_object() || !o.contains(key))
      throw LoadError(path, where.empty() ? key : where + "." + key, "missing");
    const nlohmann::json& v = o[key];
    const bool ok = type == nlohmann::json::value_t::number_float      ? v.is_number()
                    : type == nlohmann::json::value_t::number_unsigned ? v.is_number_unsigned()
                                                                       : v.type() == type;
    if (!ok) throw LoadError(path, where.empty() ? key : where + "." + key, "wrong type");
    return v;
  };
  using T = nlohmann::json::value_t;
  if (field(j, "format", "", T::string).get<std::string>() != kFormat)
    throw LoadError(path, "format", std::string("expected '") + kFormat + "'");
  const auto& version = field(j, "version", "", T::number_unsigned);
  if (version.get<std::uint64_t>() != static_cast<std::uint64_t>(kVersion)) {
    throw LoadError(path, "version",
                    "expected " + std::to_string(kVersion) + ", found " + version.dump() +
                        " (a folder of another gwdebug version: give a new folder)");
  }
  RunPlan p;
  p.period = field(j, "period", "", T::number_float).get<double>();
  if (!(p.period > 0) || !std::isfinite(p.period))
    throw LoadError(path, "period", "expected seconds > 0");
  if (j.is_object() && j.contains("score")) {
    p.score = field(j, "score", "", T::string).get<std::string>();
    if (p.score != "navsim") throw LoadError(path, "score", "expected \"navsim\"");
  }
  if (j.is_object() && j.contains("closed_loop")) {
    p.closed_loop = field(j, "closed_loop", "", T::string).get<std::string>();
    if (p.closed_loop != "nonreactive" && p.closed_loop != "reactive")
      throw LoadError(path, "closed_loop", "expected \"nonreactive\" or \"reactive\"");
  }
  const auto& rows = field(j, "rows", "", T::array);
  if (rows.size() > kMaxRunRows)
    throw LoadError(path, "rows",
                    "expected at most " + std::to_string(kMaxRunRows) + " rows, found " +
                        std::to_string(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string at = "rows[" + std::to_string(i) + "]";
    p.rows.push_back({field(rows[i], "label", at, T::string).get<std::string>(),
                      field(rows[i], "settings", at, T::string).get<std::string>(),
                      field(rows[i], "source", at, T::string).get<std::string>()});
  }
  const auto& scenes = field(j, "scenes", "", T::array);
  if (scenes.size() > kMaxRunScenes)
    throw LoadError(path, "scenes",
                    "expected at most " + std::to_string(kMaxRunScenes) + " scenes, found " +
                        std::to_string(scenes.size()));
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string at = "scenes[" + std::to_string(i) + "]";
    p.scenes.push_back(field(scenes[i], "name", at, T::string).get<std::string>());
    p.scene_frames.push_back(field(scenes[i], "frames", at, T::number_unsigned).get<std::size_t>());
    if (p.scene_frames.back() < 1 || p.scene_frames.back() > kMaxRunSceneFrames)
      throw LoadError(path, at + ".frames",
                      "expected 1 to " + std::to_string(kMaxRunSceneFrames) + " frames");
  }
  if (p.rows.empty()) throw LoadError(path, "rows", "empty");
  if (p.scenes.empty()) throw LoadError(path, "scenes", "empty");
  if (p.units() > kMaxRunUnits)
    throw LoadError(path, "scenes",
                    std::to_string(p.rows.size()) + " rows x " + std::to_string(p.scenes.size()) +
                        " scenes: expected at most " + std::to_string(kMaxRunUnits) + " units");
  return p;
}

namespace {

RunPlan read_plan(const std::string& path) {
  const auto bytes = FileBytes::read(path, kMaxJsonFileBytes);
  return parse_run_plan(bytes->text(), path);
}

}  // namespace

std::string plan_conflict(const RunPlan& a, const RunPlan& b) {
  if (std::abs(a.period - b.period) > 1e-9) {
    char here[32], there[32];
    std::snprintf(here, sizeof here, "%g", b.period);
    std::snprintf(there, sizeof there, "%g", a.period);
    return std::string("the period is ") + here + " s here, " + there + " s there";
  }
  if (a.score != b.score) {
    const auto said = [](const std::string& s) {
      return s.empty() ? "no --score" : "--score " + s;
    };
    return said(b.score) + " here, " + said(a.score) + " there";
  }
  if (a.closed_loop != b.closed_loop) {
    const auto said = [](const std::string& s) {
      return s.empty() ? "open loop" : "--closed-loop " + s;
    };
    return said(b.closed_loop) + " here, " + said(a.closed_loop) + " there";
  }
  if (a.rows.size() != b.rows.size()) {
    return std::to_string(b.rows.size()) + " rows here, " + std::to_string(a.rows.size()) +
           " there (another --grid or set of models)";
  }
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const RunRow &x = a.rows[i], &y = b.rows[i];
    const std::string row = "row " + std::to_string(i + 1) + " " + in_quotes(y.label);
    if (x.label != y.label) return row + ": labelled " + in_quotes(x.label) + " there";
    if (x.source != y.source)
      return row + ": planned by " + in_quotes(y.source) + " here, " + in_quotes(x.source) +
             " there";
    if (!same_settings(x.settings, y.settings))
      return row + ": settings are " + in_quotes(y.settings) + " here, " + in_quotes(x.settings) +
             " there";
  }
  if (a.scenes != b.scenes || a.scene_frames != b.scene_frames) {
    for (std::size_t k = 0; k < std::min(a.scenes.size(), b.scenes.size()); ++k) {
      if (a.scenes[k] != b.scenes[k])
        return "scene " + std::to_string(k + 1) + " is " + in_quotes(b.scenes[k]) + " here, " +
               in_quotes(a.scenes[k]) + " there";
      if (a.scene_frames[k] != b.scene_frames[k])
        return "scene " + in_quotes(b.scenes[k]) + " has " + std::to_string(b.scene_frames[k]) +
               " frames here, " + std::to_string(a.scene_frames[k]) + " there";
    }
    return std::to_string(b.scenes.size()) + " scenes here, " + std::to_string(a.scenes.size()) +
           " there";
  }
  return "";
}

RunStore RunStore::open(const std::string& dir, const RunPlan& plan) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "units", ec);
  if (ec) throw LoadError(dir, "", "cannot make the folder: " + ec.message());
  RunStore store;
  store.dir_ = dir;
  store.plan_ = plan;
  const std::string manifest = store.manifest_path();
  if (!fs::exists(manifest)) {
    write_file_atomically(manifest, plan_json(plan).dump(2) + "\n");
    return store;
  }
  const RunPlan there = read_plan(manifest);
  if (const std::string c = plan_conflict(there, plan); !c.empty()) {
    throw LoadError(manifest, "",
                    "holds another run (" + c +
                        "); resume with the same scenes, models and "
                        "settings, or give another folder");
  }
  return store;
}

RunStore RunStore::read(const std::string& dir) {
  RunStore store;
  store.dir_ = dir;
  if (!fs::is_directory(dir)) throw LoadError(dir, "", "no such folder");
  store.plan_ = read_plan(store.manifest_path());
  return store;
}

std::string RunStore::manifest_path() const {
  return (fs::path(dir_) / "run.json").string();
}

std::string unit_key(const RunPlan& plan, std::size_t row, std::size_t scene) {
  const RunRow& r = plan.rows.at(row);
  char period[32];
  std::snprintf(period, sizeof period, "%.9g", plan.period);
  const std::string what = r.label + '\n' + canonical_settings(r.settings) + '\n' + r.source +
                           '\n' + plan.score + '\n' + plan.closed_loop + '\n' + period + '\n' +
                           plan.scenes.at(scene) + '\n' +
                           std::to_string(plan.scene_frames.at(scene));
  return fnv1a_hex(what).substr(0, 12);
}

std::string RunStore::unit_path(std::size_t row, std::size_t scene) const {
  char name[72];
  std::snprintf(name, sizeof name, "row%04zu-scene%06zu-%s.csv", row + 1, scene + 1,
                unit_key(plan_, row, scene).c_str());
  return (fs::path(dir_) / "units" / name).string();
}

std::optional<std::vector<FrameResult>> RunStore::load(std::size_t row, std::size_t scene) const {
  const std::string path = unit_path(row, scene);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::vector<FrameResult> results = load_per_frame_csv(path);
  const std::string& name = plan_.scenes[scene];
  if (results.size() != plan_.scene_frames[scene]) {
    throw LoadError(path, "",
                    "holds " + std::to_string(results.size()) + " frames, scene " +
                        in_quotes(name) + " has " + std::to_string(plan_.scene_frames[scene]));
  }
  const RunRow& planned = plan_.rows[row];
  // A planner's rows carry its own name; every other row is named by its label.
  const bool own_name = planned.source.rfind("planner", 0) == 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const FrameResult& r = results[i];
    const std::string line = "line " + std::to_string(i + 2);
    if (r.scene != name || r.frame != i) {
      throw LoadError(path, line,
                      "expected scene " + in_quotes(printable(name, 80)) + " frame " +
                          std::to_string(i) + ", found " + in_quotes(printable(r.scene, 80)) +
                          " frame " + std::to_string(r.frame));
    }
    const std::string& method = own_name ? results.front().method : planned.label;
    if (r.method != method)
      throw LoadError(path, line + ".method",
                      "expected " + in_quotes(printable(method, 80)) + ", found " +
                          in_quotes(printable(r.method, 80)));
    if (!planned.settings.empty() && !same_settings(r.settings, planned.settings))
      throw LoadError(path, line + ".settings",
                      "expected this row's settings " +
                          in_quotes(printable(planned.settings, 120)) + ", found " +
                          in_quotes(printable(r.settings, 120)));
  }
  return results;
}

void RunStore::save(std::size_t row, std::size_t scene,
                    const std::vector<FrameResult>& results) const {
  write_file_atomically(unit_path(row, scene), per_frame_csv(results));
}

std::string RunStore::closed_loop_unit_path(std::size_t row, std::size_t scene) const {
  char name[80];
  std::snprintf(name, sizeof name, "row%04zu-scene%06zu-%s.closed_loop.json", row + 1, scene + 1,
                unit_key(plan_, row, scene).c_str());
  return (fs::path(dir_) / "units" / name).string();
}

std::optional<ClosedLoopUnitRecord> RunStore::load_closed_loop(std::size_t row,
                                                               std::size_t scene) const {
  const std::string path = closed_loop_unit_path(row, scene);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  ClosedLoopUnitRecord r =
      parse_closed_loop_unit(FileBytes::read(path, kMaxJsonFileBytes)->text(), path);
  const std::string& name = plan_.scenes[scene];
  if (r.scene != name)
    throw LoadError(path, "scene", "expected " + in_quotes(name) + ", found " + in_quotes(r.scene));
  return r;
}

void RunStore::save_closed_loop(std::size_t row, std::size_t scene,
                                const ClosedLoopUnitRecord& r) const {
  write_file_atomically(closed_loop_unit_path(row, scene), closed_loop_unit_json(r));
}

std::string file_fingerprint(const std::string& path) {
  return fnv1a_hex(FileBytes::read(path, kMaxBinaryFileBytes)->text());
}

void UnitTally::add(const RunPlan& plan, std::size_t row, std::size_t scene,
                    const std::string& detail) {
  ++count;
  ++by_row[row];
  ++by_scene[scene];
  if (first.size() < kListed) {
    first.push_back("row " + in_quotes(printable(plan.rows[row].label, 60)) + " x scene " +
                    in_quotes(printable(plan.scenes[scene], 60)) + detail);
  }
}

std::vector<std::string> UnitTally::summary(const RunPlan& plan, const std::string& what) const {
  std::vector<std::string> lines;
  if (empty()) return lines;
  const auto counts = [&](const std::map<std::size_t, std::size_t>& by, const char* kind,
                          const std::vector<std::string>& names) {
    std::string line = what + " by " + kind + ":";
    std::size_t shown = 0;
    for (const auto& [index, n] : by) {
      if (shown++ == kListed) {
        line += " ... and " + std::to_string(by.size() - kListed) + " more " + kind + "s";
        break;
      }
      line += (shown > 1 ? ", " : " ") + in_quotes(printable(names[index], 40)) + " " +
              std::to_string(n);
    }
    return line;
  };
  std::vector<std::string> row_names;
  for (const RunRow& r : plan.rows) row_names.push_back(r.label);
  lines.push_back(counts(by_row, "row", row_names));
  lines.push_back(counts(by_scene, "scene", plan.scenes));
  for (const std::string& u : first) lines.push_back(what + ": " + u);
  if (count > first.size())
    lines.push_back("... and " + std::to_string(count - first.size()) + " more units");
  return lines;
}

}  // namespace gw::eval
