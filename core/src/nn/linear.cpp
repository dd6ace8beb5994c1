#include "gw/nn/linear.hpp"

namespace gw::nn {

void Linear::forward(const MatRef& x, Mat& y) const {
  ensure(y, x.rows(), weight.rows());
  y.noalias() = x * weight.transpose();
  y.rowwise() += bias;
}

void Linear::forward_block(const MatRef& x, Eigen::Index col0, Mat& y) const {
  ensure(y, x.rows(), weight.rows());
  y.noalias() = x * weight.middleCols(col0, x.cols()).transpose();
}

}  // namespace gw::nn
