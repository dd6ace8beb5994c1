#include "gw/nn/linear.hpp"

namespace gw::nn {

void Linear::forward(const MatRef& x, Mat& y) const {
  ensure(y, x.rows(), weight.rows());
  multiply_streamed(x, weight_t, y);
  y.rowwise() += bias;
}

void Linear::forward_with_shared(const MatRef& x, const MatRef& s, bool s_first, Mat& shared,
                                 Mat& y) const {
  const Eigen::Index xc = x.cols(), sc = s.cols(), x0 = s_first ? sc : 0, s0 = s_first ? 0 : xc;
  ensure(shared, 1, out());
  multiply_streamed(s, weight_t.middleRows(s0, sc), shared);
  shared += bias;
  ensure(y, x.rows(), out());
  multiply_streamed(x, weight_t.middleRows(x0, xc), y);
  y.rowwise() += shared.row(0);
}

}  // namespace gw::nn
