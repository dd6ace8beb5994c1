#include "gw/nn/gru_cell.hpp"

#include <cmath>

#include "gw/nn/activations.hpp"
#include "gw/nn/linear.hpp"

namespace gw::nn {

void GruCell::forward(const MatRef& x, const MatRef& h, Mat& gi, Mat& gh, Mat& h_out) const {
  const Eigen::Index H = hidden();
  ensure(gi, x.rows(), 3 * H);
  multiply_streamed(x, weight_ih_t, gi);
  gi.rowwise() += bias_ih;
  step(gi, h, gh, h_out);
}

void GruCell::step(const MatRef& gi, const MatRef& h, Mat& gh, Mat& h_out) const {
  const Eigen::Index H = hidden();
  ensure(gh, h.rows(), 3 * H);
  multiply_streamed(h, weight_hh_t, gh);
  gh.rowwise() += bias_hh;
  ensure(h_out, h.rows(), H);
  for (Eigen::Index b = 0; b < h.rows(); ++b) {
    for (Eigen::Index j = 0; j < H; ++j) {
      const float r = sigmoid(gi(b, j) + gh(b, j));
      const float z = sigmoid(gi(b, H + j) + gh(b, H + j));
      const float n = std::tanh(gi(b, 2 * H + j) + r * gh(b, 2 * H + j));
      h_out(b, j) = (1.0f - z) * n + z * h(b, j);
    }
  }
}

}  // namespace gw::nn
