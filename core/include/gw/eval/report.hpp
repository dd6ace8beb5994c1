#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gw/eval/confidence.hpp"
#include "gw/eval/evaluation.hpp"

namespace gw::eval {

// The intervals of every row's means and, for every row but the base, its paired difference
// from the base (eval --ci, --paired): what the tables print beside the means.
struct RowStatistics {
  MeanIntervals interval{};
  std::optional<PairedDifference> paired;  // empty for the base row
};
struct TableStatistics {
  Bootstrap bootstrap;
  std::size_t base = 0;  // the row the others are paired with
  int scenes = 0;        // distinct scenes over all rows
  std::vector<RowStatistics> rows;
};
// Rows are matched to their frames by method name (each row's frames carry it).
TableStatistics table_statistics(const std::vector<EvalRow>& rows,
                                 const std::vector<FrameResult>& frames, const Bootstrap& b,
                                 std::size_t base);

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

// The CSV columns: method,scenes,frames,l2_1s..l2_6s,l2_avg,col_1s..col_6s,col_avg,replan_ms,
// then the collisions by what was hit: col_moving_1s..6s,col_moving_avg,col_static_1s..6s,
// col_static_avg, then the driving score's means (empty without --score navsim):
// nc,dac,ddc,tlc,ep,ttc,lk,c,hc,ec,pdms,epdms. With `stats`, then per mean column (l2_1s ..
// l2_avg, col_1s .. col_avg, pdms, epdms) its interval NAME_lo,NAME_hi, then the paired
// difference from the base row d_NAME,d_NAME_lo,d_NAME_hi (empty on the base row).
std::string csv_table(const std::vector<EvalRow>& rows, const TableStatistics* stats = nullptr);

// A Markdown table with L2 and collision columns at the given whole-second horizons (1..6), the
// averages when `averages`, and the median replan time when `replan_time`; with `stats` each mean
// as "1.82 [1.51, 2.14]".
std::string markdown_table(const std::vector<EvalRow>& rows, const std::vector<int>& horizons,
                           bool averages, bool replan_time, const TableStatistics* stats = nullptr);

// Every row's paired difference from the base row at the same columns, "+0.31 [0.12, 0.50] *"
// where the interval excludes zero, and a line saying what was resampled; "" for one row.
std::string paired_table(const std::vector<EvalRow>& rows, const TableStatistics& stats,
                         const std::vector<int>& horizons, bool averages);

// NAVSIM's driving score of the rows that have one (eval --score navsim): PDMS, EPDMS and each
// sub-score's mean over the frames where the scene can say it (n/a where none can); "" when no
// row has one. With `stats`, PDMS and EPDMS with their intervals.
std::string driving_table(const std::vector<EvalRow>& rows, const TableStatistics* stats = nullptr);

}  // namespace gw::eval
