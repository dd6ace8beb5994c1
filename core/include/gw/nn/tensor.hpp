#pragma once

#include <Eigen/Core>

namespace gw::nn {

// Row-major like PyTorch, so a [rows, cols] tensor's data maps directly.
using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vec = Eigen::Matrix<float, 1, Eigen::Dynamic>;  // a row vector
using MatRef = Eigen::Ref<const Mat>;
using MatMap = Eigen::Map<Mat>;
using ConstMatMap = Eigen::Map<const Mat>;

// Resizes only when the shape changes, so steady-state replans do not allocate.
inline void ensure(Mat& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols) m.resize(rows, cols);
}
inline void ensure(Vec& v, Eigen::Index n) {
  if (v.size() != n) v.resize(n);
}

}  // namespace gw::nn
