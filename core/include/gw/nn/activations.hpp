#pragma once

#include <cmath>

#include "gw/nn/tensor.hpp"

namespace gw::nn {

inline void relu_inplace(Mat& x) {
  x = x.cwiseMax(0.0f);
}

inline float sigmoid(float v) {
  return 1.0f / (1.0f + std::exp(-v));
}

// Softmax over each row (numerically stable: the row maximum is subtracted first).
void softmax_rows(Mat& x);

}  // namespace gw::nn
