#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gw/eval/frame_result.hpp"

namespace gw::eval {

// The means eval's tables report, as columns: L2 at 1..6 s and their average (m), the collision
// rate at 1..6 s and its average (%), PDMS and EPDMS (--score navsim). Each is computed exactly as
// summarise() computes it (means over the row's scored frames).
inline constexpr int kMeanColumns = 16;
inline constexpr int kL2Avg = 6, kCollisionFirst = 7, kCollisionAvg = 13, kPdms = 14, kEpdms = 15;
using MeanColumns = std::array<double, kMeanColumns>;
std::string mean_column_name(int column);  // "l2_1s" ... "l2_avg", "col_1s" ..., "pdms", "epdms"

// A percentile bootstrap over scenes, not frames: the frames of one scene are not independent (a
// planner that fails a scene fails most of its frames), so a scene is what is resampled. The
// seed and the resample count are fixed, so a run, its shards merged and its rerun give the same
// intervals.
struct Bootstrap {
  double level = 0.95;  // of the central interval
  int resamples = 2000;
  std::uint64_t seed = 0x67776465627567ull;  // "gwdebug"
};

struct Interval {
  double lo = 0, hi = 0;  // NaN: no interval (fewer than two scenes, or the mean is undefined)
  bool defined() const;
  bool excludes_zero() const { return defined() && (lo > 0 || hi < 0); }
};
using MeanIntervals = std::array<Interval, kMeanColumns>;

// The intervals of a row's means, from its frames' results (any order; scenes by name).
MeanIntervals mean_intervals(const std::vector<FrameResult>& results, const Bootstrap& b);

// A row minus a base row, frame by frame: only the frames both scored, matched by scene and
// frame; resampled by scene, both rows with the same scenes each time.
struct PairedDifference {
  MeanColumns difference{};
  MeanIntervals interval{};
  int frames = 0, scenes = 0;  // matched
};
PairedDifference paired_difference(const std::vector<FrameResult>& row,
                                   const std::vector<FrameResult>& base, const Bootstrap& b);

// The q-quantile (0..1) of sorted values, linearly interpolated between order statistics (as
// numpy.quantile's default).
double quantile_of_sorted(const std::vector<double>& sorted, double q);

}  // namespace gw::eval
