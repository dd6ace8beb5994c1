#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gw/eval/frame_result.hpp"
#include "gw/eval/result_ranking.hpp"

namespace gw::viewer {

// An evaluation's per-frame results opened in the failure finder (File > Open evaluation
// results, --results FILE.csv, a dropped .csv): the worst frames of one row over every scene of
// the run, and the way to each of them.
class EvalResults {
 public:
  // Throws LoadError naming the file, the line and the column.
  static std::shared_ptr<EvalResults> load(const std::string& path);
  // Results made in the window (a Sweep cell's frames), named `name` in the tab.
  static std::shared_ptr<EvalResults> of(const std::string& name,
                                         std::vector<eval::FrameResult> results,
                                         const std::string& scene_folder);

  const std::string& path() const { return path_; }
  const std::vector<eval::FrameResult>& results() const { return results_; }
  const std::vector<std::string>& methods() const { return methods_; }

  int method = 0;     // index into methods()
  int criterion = 0;  // eval::ResultCriterion
  int horizon_s = 6;  // the longest horizon the file has scores for, at first
  // Where scene NAME is looked for first, as NAME.gwscene.json; then the file's folder and the
  // open scene's.
  std::string scene_folder;
  bool select_tab = true;  // the failure finder shows this file's tab once, when it is opened

  // Ranked for the current method, criterion and horizon (kept until one of them changes).
  const std::vector<eval::RankedResult>& ranked();
  // The scene file of `name`, or "" when none of the folders has it.
  std::string find_scene(const std::string& name, const std::string& open_scene_path);

  // A row clicked: opened at the start of the next UI frame (apply_pending_jump).
  std::optional<std::size_t> pending_jump;  // index into results()

 private:
  std::string path_;
  std::vector<eval::FrameResult> results_;
  std::vector<std::string> methods_;
  std::vector<eval::RankedResult> ranked_;
  int ranked_for_[3] = {-1, -1, -1};
  std::map<std::string, std::string> found_;  // (folders + name) -> path or ""
};

}  // namespace gw::viewer
