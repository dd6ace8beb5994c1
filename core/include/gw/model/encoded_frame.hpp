#pragma once

#include "gw/nn/tensor.hpp"

namespace gw::model {

// What the head consumes: instance features and queries, from the encoders or recorded tensors.
struct EncodedFrame {
  nn::Mat f;             // [N, C] instance features f_i
  nn::Vec f_ego;         // [C]
  nn::Mat q_motion;      // [N * M, C], row n * M + m
  nn::Mat q_ego;         // [M_ego, C] planning queries
  nn::Mat map_elements;  // [P, C] (empty when a scene records only the pooled map)
  nn::Vec map_pooled;    // [C] M, the pooled map embedding
  // True when row n * M + m of q_motion is f_n + mode_queries[m] (the encoders make them so);
  // the head then normalises and projects agents and modes separately instead of every pair.
  bool q_motion_is_f_plus_mode = false;
};

}  // namespace gw::model
