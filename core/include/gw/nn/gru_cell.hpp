#pragma once

#include "gw/nn/tensor.hpp"

namespace gw::nn {

// torch.nn.GRUCell: gates stacked (r, z, n) in weight_ih [3H, in] and weight_hh [3H, H];
// n = tanh(W_in x + b_in + r ⊙ (W_hn h + b_hn)), h' = (1 − z) ⊙ n + z ⊙ h.
struct GruCell {
  Mat weight_ih, weight_hh;
  Vec bias_ih, bias_hh;

  int hidden() const { return static_cast<int>(weight_hh.cols()); }
  void forward(const MatRef& x, const MatRef& h, Mat& gi, Mat& gh, Mat& h_out) const;
};

}  // namespace gw::nn
