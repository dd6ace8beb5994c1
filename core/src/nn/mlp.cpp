#include "gw/nn/mlp.hpp"

#include "gw/nn/activations.hpp"

namespace gw::nn {

void Mlp::forward(const MatRef& x, Mat& hidden, Mat& y) const {
  fc1.forward(x, hidden);
  relu_inplace(hidden);
  fc2.forward(hidden, y);
}

}  // namespace gw::nn
