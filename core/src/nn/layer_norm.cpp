#include "gw/nn/layer_norm.hpp"

#include <cmath>

namespace gw::nn {

void LayerNorm::forward_inplace(Mat& x) const {
  const float n = static_cast<float>(x.cols());
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    auto row = x.row(r);
    const float mean = row.sum() / n;
    const float var = (row.array() - mean).square().sum() / n;
    const float inv = 1.0f / std::sqrt(var + eps);
    row = ((row.array() - mean) * inv * weight.array() + bias.array()).matrix();
  }
}

}  // namespace gw::nn
