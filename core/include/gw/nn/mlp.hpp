#pragma once

#include "gw/nn/linear.hpp"

namespace gw::nn {

// fc2(relu(fc1(x))), the reference's MLP.
struct Mlp {
  Linear fc1;
  Linear fc2;

  // `hidden` is caller-owned scratch so that repeated calls do not allocate.
  void forward(const MatRef& x, Mat& hidden, Mat& y) const;
};

}  // namespace gw::nn
