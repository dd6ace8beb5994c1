#pragma once

#include "gw/nn/tensor.hpp"

namespace gw::nn {

// torch.nn.LayerNorm over the last dimension (biased variance, eps inside the square root).
struct LayerNorm {
  Vec weight;
  Vec bias;
  float eps = 1e-5f;

  void forward_inplace(Mat& x) const;
};

}  // namespace gw::nn
