#pragma once

#include "gw/model/model_config.hpp"

namespace gw::model {

// Floating-point operations (a multiply-add counts 2) of one replan as GraphWorldHead computes
// it: only selected rows through the flow, the f_ego half of f_imp and the shared half of the
// velocity field's first layer once. `selected_rows` = selected agents + 1 (the ego).
double replan_flops(const Architecture& a, const InferenceSettings& s, int agents,
                    int selected_rows);

}  // namespace gw::model
