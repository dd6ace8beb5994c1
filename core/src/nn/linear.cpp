#include "gw/nn/linear.hpp"

namespace gw::nn {

void Linear::forward(const MatRef& x, Mat& y) const {
  ensure(y, x.rows(), weight.rows());
  multiply_transposed(x, weight, y);
  y.rowwise() += bias;
}

void Linear::forward_block(const MatRef& x, Eigen::Index col0, Mat& y) const {
  ensure(y, x.rows(), weight.rows());
  multiply_transposed(x, weight.middleCols(col0, x.cols()), y);
}

}  // namespace gw::nn
