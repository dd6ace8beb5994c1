#pragma once

#include "gw/model/neighbour_selection.hpp"
#include "gw/nn/tensor.hpp"

namespace gw::model {

// Decoded::plan_motion_attn per neighbour slot: row q is plan query q, column j < K its attention
// to slot j's agent summed over that agent's modes (0 for padding and the ego's own slot), column
// K its attention to W_ego. head < 0: the mean over heads. Empty without plan_attends_motion.
nn::Mat plan_attention_by_slot(const nn::Mat& plan_motion_attn, int heads, int head,
                               const NeighbourSelection& selection, int agents);

}  // namespace gw::model
