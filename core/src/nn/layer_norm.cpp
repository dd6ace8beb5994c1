#include "gw/nn/layer_norm.hpp"

#include <Eigen/Core>

#include <cmath>

#include "gw/nn/parallel_rows.hpp"

namespace gw::nn {

void LayerNorm::forward_inplace(Mat& x) const {
  const float n = static_cast<float>(x.cols());
  for_each_row(x.rows(), Eigen::nbThreads() > 1 && x.rows() >= 2048, [&](Eigen::Index r) {
    auto row = x.row(r);
    const float mean = row.sum() / n;
    const float var = (row.array() - mean).square().sum() / n;
    const float inv = 1.0f / std::sqrt(var + eps);
    row = ((row.array() - mean) * inv * weight.array() + bias.array()).matrix();
  });
}

}  // namespace gw::nn
