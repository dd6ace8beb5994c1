#pragma once

#include <vector>

#include "gw/nn/linear.hpp"
#include "gw/nn/tensor.hpp"

namespace gw::nn {

// torch.nn.MultiheadAttention (batch_first, key = value) with the packed in-projection
// in_proj_weight = [W_q; W_k; W_v] of shape [3C, C], and per-head attention weights.
struct MultiheadAttention {
  int heads = 1;
  Mat in_proj_weight;  // [3C, C]
  Vec in_proj_bias;    // [3C]
  Linear out_proj;
  Mat in_proj_weight_t;  // its transpose padded for multiply_streamed, made by prepare()

  void prepare() {
    in_proj_weight_t = transposed_padded(in_proj_weight);
    out_proj.prepare();
  }

  struct Scratch {
    Mat q, k, v, scores, context;
  };

  int dim() const { return static_cast<int>(in_proj_weight.cols()); }
  // query [nq, C], kv [nk, C]; key_valid[j] == 0 masks key j out (as key_padding_mask = True).
  // Writes out [nq, C] and, when `weights` is given, weights [heads * nq, nk]: row h * nq + i
  // holds head h's attention of query i.
  void forward(const MatRef& query, const MatRef& kv, const std::vector<char>& key_valid,
               Scratch& s, Mat& out, Mat* weights) const;
};

}  // namespace gw::nn
