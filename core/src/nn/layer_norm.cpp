#include "gw/nn/layer_norm.hpp"

#include <Eigen/Core>

#include <cmath>

namespace gw::nn {

void LayerNorm::forward_inplace(Mat& x) const {
  const float n = static_cast<float>(x.cols());
  const int threads = Eigen::nbThreads();
#pragma omp parallel for num_threads(threads) if (threads > 1 && x.rows() >= 2048)
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    auto row = x.row(r);
    const float mean = row.sum() / n;
    const float var = (row.array() - mean).square().sum() / n;
    const float inv = 1.0f / std::sqrt(var + eps);
    row = ((row.array() - mean) * inv * weight.array() + bias.array()).matrix();
  }
}

}  // namespace gw::nn
