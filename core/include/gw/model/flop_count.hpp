#pragma once

#include "gw/model/model_config.hpp"

namespace gw::model {

// Floating-point operations (a multiply-add counts 2) of one replan as GraphWorldHead computes
// it: only selected rows through the flow; the inputs every row shares (f_ego in f_imp, c_int in
// phi_a, [mean Q~_ego, M] in phi_tgt, the map in the GRU, the velocity field's condition) once.
// `selected_rows` = selected agents + 1 (the ego); `queries_f_plus_mode`: the motion queries came
// from the encoders (EncodedFrame's flag).
double replan_flops(const Architecture& a, const InferenceSettings& s, int agents,
                    int selected_rows, bool queries_f_plus_mode);

}  // namespace gw::model
