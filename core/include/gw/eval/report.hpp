#pragma once

#include <string>
#include <vector>

#include "gw/eval/evaluation.hpp"

namespace gw::eval {

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

// The CSV columns: method,scenes,frames,l2_1s..l2_6s,l2_avg,col_1s..col_6s,col_avg,replan_ms,
// then the collisions by what was hit: col_moving_1s..6s,col_moving_avg,col_static_1s..6s,
// col_static_avg, then the driving score's means (empty without --score navsim):
// nc,dac,ddc,tlc,ep,ttc,lk,c,hc,ec,pdms,epdms.
std::string csv_table(const std::vector<EvalRow>& rows);

// A Markdown table with L2 and collision columns at the given whole-second horizons (1..6), the
// averages when `averages`, and the median replan time when `replan_time`.
std::string markdown_table(const std::vector<EvalRow>& rows, const std::vector<int>& horizons,
                           bool averages, bool replan_time);

// NAVSIM's driving score of the rows that have one (eval --score navsim): PDMS, EPDMS and each
// sub-score's mean over the frames where the scene can say it (n/a where none can); "" when no
// row has one.
std::string driving_table(const std::vector<EvalRow>& rows);

}  // namespace gw::eval
