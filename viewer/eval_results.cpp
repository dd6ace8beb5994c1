#include "eval_results.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "gw/eval/per_frame_csv.hpp"
#include "gw/load_error.hpp"

namespace gw::viewer {

namespace fs = std::filesystem;

std::shared_ptr<EvalResults> EvalResults::load(const std::string& path) {
  auto results = eval::load_per_frame_csv(path);
  if (results.empty()) throw LoadError(path, "", "no results in this file");
  return of(path, std::move(results), fs::path(path).parent_path().string());
}

std::shared_ptr<EvalResults> EvalResults::of(const std::string& name,
                                             std::vector<eval::FrameResult> results,
                                             const std::string& scene_folder) {
  auto r = std::make_shared<EvalResults>();
  r->path_ = name;
  r->results_ = std::move(results);
  r->methods_ = eval::result_methods(r->results_);
  // The first row that planned with modes (a model or planner), not a baseline.
  for (const eval::FrameResult& f : r->results_) {
    if (f.chosen_mode < 0) continue;
    r->method = static_cast<int>(std::find(r->methods_.begin(), r->methods_.end(), f.method) -
                                 r->methods_.begin());
    break;
  }
  r->horizon_s = 1;
  for (const eval::FrameResult& f : r->results_) {
    if (!f.scores) continue;
    for (int h = 6; h > r->horizon_s; --h) {
      if (std::isfinite(f.scores->l2[static_cast<std::size_t>(h - 1)])) r->horizon_s = h;
    }
  }
  r->scene_folder = scene_folder;
  return r;
}

const std::vector<eval::RankedResult>& EvalResults::ranked() {
  const int key[3] = {method, criterion, horizon_s};
  if (!std::equal(key, key + 3, ranked_for_)) {
    const std::string& m = methods_.at(static_cast<std::size_t>(method));
    ranked_ = eval::rank_results(results_, m, criterion, horizon_s);
    std::copy(key, key + 3, ranked_for_);
  }
  return ranked_;
}

std::string EvalResults::find_scene(const std::string& name, const std::string& open_scene_path) {
  const std::vector<std::string> folders{scene_folder, fs::path(path_).parent_path().string(),
                                         fs::path(open_scene_path).parent_path().string()};
  std::string key = name;
  for (const std::string& f : folders) key += "\n" + f;
  if (const auto it = found_.find(key); it != found_.end()) return it->second;
  std::string found;
  for (const std::string& f : folders) {
    const fs::path candidate = fs::path(f.empty() ? "." : f) / (name + ".gwscene.json");
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) {
      found = candidate.string();
      break;
    }
  }
  return found_[key] = found;
}

}  // namespace gw::viewer
