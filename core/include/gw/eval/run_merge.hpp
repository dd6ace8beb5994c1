#pragma once

#include <string>
#include <vector>

#include "gw/eval/evaluation.hpp"
#include "gw/eval/run_store.hpp"

namespace gw::eval {

// The folders of shards (or resumed runs) of one run, put together: the same rows and per-frame
// results a single run computes, in the same order, so the tables are equal bit for bit.
struct MergedRun {
  RunPlan plan;
  std::vector<EvalRow> rows;           // rows with at least one unit found
  std::vector<FrameResult> per_frame;  // row-major, scene then frame order
  std::size_t found = 0;               // distinct units found
  UnitTally missing;
  UnitTally duplicated;  // the same unit in more than one folder (equal results)
};

// Throws LoadError naming the folder whose run.json differs from the first folder's (mixed
// settings, periods, models or scenes), or a unit found twice with different results.
MergedRun merge_runs(const std::vector<std::string>& dirs);

}  // namespace gw::eval
