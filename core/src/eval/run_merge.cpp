#include "gw/eval/run_merge.hpp"

#include <cmath>
#include <optional>

#include "gw/eval/per_frame_csv.hpp"
#include "gw/load_error.hpp"

namespace gw::eval {

namespace {

// The results as a merge compares them: everything but the replan times, which differ between
// any two runs.
std::string without_times(std::vector<FrameResult> results) {
  for (FrameResult& r : results) r.replan_ms = std::nan("");
  return per_frame_csv(results);
}

}  // namespace

MergedRun merge_runs(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw LoadError("eval merge", "", "no folders to merge");
  std::vector<RunStore> stores;
  for (const std::string& d : dirs) stores.push_back(RunStore::read(d));
  MergedRun out;
  out.plan = stores.front().plan();
  for (std::size_t i = 1; i < stores.size(); ++i) {
    if (const std::string c = plan_conflict(out.plan, stores[i].plan()); !c.empty()) {
      throw LoadError(stores[i].manifest_path(), "",
                      "not a shard of the run in " + dirs.front() + ": " + c);
    }
  }
  const RunPlan& plan = out.plan;
  for (std::size_t j = 0; j < plan.rows.size(); ++j) {
    std::vector<FrameResult> row_results;
    bool any = false;
    for (std::size_t k = 0; k < plan.scenes.size(); ++k) {
      std::optional<std::vector<FrameResult>> unit;
      std::size_t from = 0;
      for (std::size_t i = 0; i < stores.size(); ++i) {
        auto found = stores[i].load(j, k);
        if (!found) continue;
        if (!unit) {
          unit = std::move(found);
          from = i;
          continue;
        }
        if (without_times(*found) != without_times(*unit)) {
          throw LoadError(stores[i].unit_path(j, k), "",
                          "differs from " + stores[from].unit_path(j, k) +
                              " (the same unit with other results)");
        }
        out.duplicated.add(plan, j, k, " in " + dirs[from] + " and " + dirs[i]);
      }
      if (!unit) {
        out.missing.add(plan, j, k);
        continue;
      }
      ++out.found;
      any = true;
      row_results.insert(row_results.end(), unit->begin(), unit->end());
    }
    if (!any) continue;
    // The row is named as the run named it: after its results (a planner's own name).
    const std::string method =
        row_results.empty() ? plan.rows[j].label : row_results.front().method;
    out.rows.push_back(summarise(method, row_results));
    out.per_frame.insert(out.per_frame.end(), row_results.begin(), row_results.end());
  }
  return out;
}

}  // namespace gw::eval
