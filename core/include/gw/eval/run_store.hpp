#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gw/eval/closed_loop_unit.hpp"
#include "gw/eval/frame_result.hpp"

namespace gw::eval {

// What a run.json may declare (eval merge checks every unit of it).
inline constexpr std::size_t kMaxRunRows = 10000;
inline constexpr std::size_t kMaxRunScenes = 1000000;
inline constexpr std::size_t kMaxRunSceneFrames = 1000000;
inline constexpr std::size_t kMaxRunUnits = 1000000;

// One row of a run as it is planned: its label, its settings (debug::describe_settings) and what
// plans it ("weights FINGERPRINT", "planner: COMMAND", "recorded", "" for constant velocity).
struct RunRow {
  std::string label, settings, source;
  bool operator==(const RunRow&) const = default;
};

// What a run evaluates. Its units are (row, scene) pairs, row-major; shards, resumed runs and
// merges all agree on these indices, so two runs whose plans agree can be merged.
struct RunPlan {
  std::vector<RunRow> rows;
  std::vector<std::string> scenes;  // scene names, in the order evaluated
  std::vector<std::size_t> scene_frames;
  double period = 0;
  std::string score;        // eval --score: "" or "navsim"
  std::string closed_loop;  // eval --closed-loop: "", "nonreactive" or "reactive"
  std::size_t units() const { return rows.size() * scenes.size(); }
};

// The first difference that keeps two plans from being one run ("" when there is none), said
// from `b`'s side: "row 2 'tau=5 K=4': settings are 'tau=5 K=4 S=2' here, 'tau=5 K=4 S=1' there".
std::string plan_conflict(const RunPlan& a, const RunPlan& b);

// Units a message is about (missing or duplicated in a merge): how many, the first few, and how
// many per row and per scene, so that a message stays short whatever the run declares.
struct UnitTally {
  static constexpr std::size_t kListed = 20;
  std::size_t count = 0;
  std::vector<std::string> first;  // the first kListed: "row 'tau=5' x scene 'a'" and a detail
  std::map<std::size_t, std::size_t> by_row, by_scene;
  void add(const RunPlan& plan, std::size_t row, std::size_t scene, const std::string& detail = "");
  std::size_t size() const { return count; }
  bool empty() const { return count == 0; }
  // Lines for stderr: "WHAT by row: 'a' 3, 'b' 1", the same by scene (kListed of each at most),
  // then the first units.
  std::vector<std::string> summary(const RunPlan& plan, const std::string& what) const;
};

// A folder of finished units (eval --resume DIR): DIR/run.json holds the plan, DIR/units/ one
// per-frame CSV per finished unit, each written atomically, so a run killed at any point leaves
// only whole units behind.
class RunStore {
 public:
  // Creates DIR and its run.json, or checks that the run.json there is this plan's. Throws
  // LoadError(DIR/run.json, ...) naming the difference.
  static RunStore open(const std::string& dir, const RunPlan& plan);
  // An existing folder, for eval merge: its run.json read, nothing written.
  static RunStore read(const std::string& dir);

  const RunPlan& plan() const { return plan_; }
  const std::string& dir() const { return dir_; }
  std::string manifest_path() const;
  std::string unit_path(std::size_t row, std::size_t scene) const;

  // The unit's results when it finished; empty when not. Throws LoadError for a damaged file.
  std::optional<std::vector<FrameResult>> load(std::size_t row, std::size_t scene) const;
  void save(std::size_t row, std::size_t scene, const std::vector<FrameResult>& results) const;
  // The same for a closed-loop run's units (one JSON record each, closed_loop_unit.hpp): a unit
  // of another scene or with a damaged record throws LoadError.
  std::string closed_loop_unit_path(std::size_t row, std::size_t scene) const;
  std::optional<ClosedLoopUnitRecord> load_closed_loop(std::size_t row, std::size_t scene) const;
  void save_closed_loop(std::size_t row, std::size_t scene, const ClosedLoopUnitRecord& r) const;

 private:
  std::string dir_;
  RunPlan plan_;
};

// 12 hex digits naming what plans a unit (its row's label, settings and source, the scene, the
// scoring): part of the unit's file name, so that a folder whose run.json is gone or replaced never
// passes one run's units off as another's.
std::string unit_key(const RunPlan& plan, std::size_t row, std::size_t scene);

// A run.json's text, named `path` in messages. Throws LoadError naming the field.
RunPlan parse_run_plan(std::string_view text, const std::string& path);

// A 64-bit FNV-1a fingerprint of a file's bytes, as 16 hex digits: tells weight files apart.
std::string file_fingerprint(const std::string& path);

}  // namespace gw::eval
