#pragma once

#include "gw/nn/streamed_product.hpp"
#include "gw/nn/tensor.hpp"

namespace gw::nn {

// torch.nn.GRUCell: gates stacked (r, z, n) in weight_ih [3H, in] and weight_hh [3H, H];
// n = tanh(W_in x + b_in + r ⊙ (W_hn h + b_hn)), h' = (1 − z) ⊙ n + z ⊙ h.
struct GruCell {
  Mat weight_ih, weight_hh;
  Vec bias_ih, bias_hh;
  Mat weight_ih_t, weight_hh_t;  // transposes padded for multiply_streamed, made by prepare()

  void prepare() {
    weight_ih_t = transposed_padded(weight_ih);
    weight_hh_t = transposed_padded(weight_hh);
  }

  int hidden() const { return static_cast<int>(weight_hh.cols()); }
  void forward(const MatRef& x, const MatRef& h, Mat& gi, Mat& gh, Mat& h_out) const;
  // The same step when gi = x W_ihᵀ + b_ih is already known (inputs that do not depend on h can
  // be projected for all steps at once).
  void step(const MatRef& gi, const MatRef& h, Mat& gh, Mat& h_out) const;
};

}  // namespace gw::nn
