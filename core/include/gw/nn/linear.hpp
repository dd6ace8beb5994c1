#pragma once

#include "gw/nn/tensor.hpp"

namespace gw::nn {

// y = x Wᵀ + b, with W stored [out, in] as in torch.nn.Linear.
struct Linear {
  Mat weight;  // [out, in]
  Vec bias;    // [out]

  int in() const { return static_cast<int>(weight.cols()); }
  int out() const { return static_cast<int>(weight.rows()); }
  void forward(const MatRef& x, Mat& y) const;
  // y = x Wᵀ for the columns [col0, col0 + n) of W (a block of a concatenated input), no bias.
  void forward_block(const MatRef& x, Eigen::Index col0, Mat& y) const;
};

}  // namespace gw::nn
