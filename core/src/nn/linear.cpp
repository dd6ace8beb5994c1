#include "gw/nn/linear.hpp"

namespace gw::nn {

void Linear::forward(const MatRef& x, Mat& y) const {
  ensure(y, x.rows(), weight.rows());
  multiply_transposed(x, weight, y);
  y.rowwise() += bias;
}

}  // namespace gw::nn
