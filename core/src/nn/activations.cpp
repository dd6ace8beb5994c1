#include "gw/nn/activations.hpp"

#include <limits>

namespace gw::nn {

void softmax_rows(Mat& x) {
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const float m = x.row(r).maxCoeff();
    if (m == -std::numeric_limits<float>::infinity()) {
      x.row(r).setZero();
      continue;
    }
    float sum = 0;
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
      const float e = std::exp(x(r, c) - m);
      x(r, c) = e;
      sum += e;
    }
    x.row(r) /= sum;
  }
}

}  // namespace gw::nn
