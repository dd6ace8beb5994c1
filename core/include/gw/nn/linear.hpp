#pragma once

#include "gw/nn/streamed_product.hpp"
#include "gw/nn/tensor.hpp"

namespace gw::nn {

// y = x Wᵀ + b, with W stored [out, in] as in torch.nn.Linear.
struct Linear {
  Mat weight;    // [out, in]
  Vec bias;      // [out]
  Mat weight_t;  // Wᵀ padded for multiply_streamed, made by prepare()

  void prepare() { weight_t = transposed_padded(weight); }

  int in() const { return static_cast<int>(weight.cols()); }
  int out() const { return static_cast<int>(weight.rows()); }
  void forward(const MatRef& x, Mat& y) const;
  // y = [x | s] Wᵀ + b, or [s | x] Wᵀ + b when `s_first`, for one row s that every row of x shares:
  // s's columns of W are applied once, into `shared` (with b).
  void forward_with_shared(const MatRef& x, const MatRef& s, bool s_first, Mat& shared,
                           Mat& y) const;
};

}  // namespace gw::nn
