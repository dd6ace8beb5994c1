#pragma once

#include "gw/nn/tensor.hpp"

namespace gw::nn {

// Inputs with at most this many rows are multiplied row by row (matrix-vector products over
// the row-major weight): a blocked matrix product would repack the whole weight for a few rows.
inline constexpr Eigen::Index kRowByRowLimit = 16;

// y = x wᵀ for a row-major weight (or a block of one) w of shape [out, in]; y must be sized.
template <typename Weight>
void multiply_transposed(const MatRef& x, const Weight& w, Mat& y) {
  if (x.rows() <= kRowByRowLimit) {
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      y.row(r).transpose().noalias() = w * x.row(r).transpose();
  } else {
    y.noalias() = x * w.transpose();
  }
}

// y = x Wᵀ + b, with W stored [out, in] as in torch.nn.Linear.
struct Linear {
  Mat weight;  // [out, in]
  Vec bias;    // [out]

  int in() const { return static_cast<int>(weight.cols()); }
  int out() const { return static_cast<int>(weight.rows()); }
  void forward(const MatRef& x, Mat& y) const;
};

}  // namespace gw::nn
