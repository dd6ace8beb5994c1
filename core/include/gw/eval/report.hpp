#pragma once

#include <string>
#include <vector>

#include "gw/eval/evaluation.hpp"

namespace gw::eval {

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

// The CSV columns: method,scenes,frames,l2_1s..l2_6s,l2_avg,col_1s..col_6s,col_avg,replan_ms,
// then the collisions by what was hit: col_moving_1s..6s,col_moving_avg,col_static_1s..6s,
// col_static_avg.
std::string csv_table(const std::vector<EvalRow>& rows);

// A Markdown table with L2 and collision columns at the given whole-second horizons (1..6), the
// averages when `averages`, and the median replan time when `replan_time`.
std::string markdown_table(const std::vector<EvalRow>& rows, const std::vector<int>& horizons,
                           bool averages, bool replan_time);

}  // namespace gw::eval
