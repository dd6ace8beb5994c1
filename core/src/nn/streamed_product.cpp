#include "gw/nn/streamed_product.hpp"

#include <algorithm>
#include <cassert>

#include "gw/nn/parallel_rows.hpp"

namespace gw::nn {

namespace {

using Eigen::Index;
using Packet = Eigen::internal::packet_traits<float>::type;
constexpr int kLanes = static_cast<int>(kProductLanes);
#ifdef EIGEN_VECTORIZE_AVX512
constexpr int kMaxRows = 8;  // 32 vector registers: 8 rows × 2 packets of sums, 2 of weights
#else
constexpr int kMaxRows = 4;  // 16 vector registers
#endif
constexpr Index kParallelRows = 256;

// Rows × (Packets · kLanes) outputs from column c0 (of which `valid` are stored), summed over the
// whole input dimension. At least eight independent sums keep both FMA pipes busy through the
// FMA latency.
template <int Rows, int Packets>
void chunk(const MatRef& x, Index r0, const MatRef& wt, Index c0, Index valid, Eigen::Ref<Mat>& y) {
  using namespace Eigen::internal;
  Packet acc[Rows][Packets];
  for (int r = 0; r < Rows; ++r) {
    for (int p = 0; p < Packets; ++p) acc[r][p] = pset1<Packet>(0.0f);
  }
  const float* xr[Rows];
  for (int r = 0; r < Rows; ++r) xr[r] = x.data() + (r0 + r) * x.outerStride();
  const Index in = x.cols(), stride = wt.outerStride();
  const float* w = wt.data() + c0;
  for (Index i = 0; i < in; ++i, w += stride) {
    Packet wp[Packets];
    for (int p = 0; p < Packets; ++p) wp[p] = ploadu<Packet>(w + p * kLanes);
    for (int r = 0; r < Rows; ++r) {
      const Packet xi = pset1<Packet>(xr[r][i]);
      for (int p = 0; p < Packets; ++p) acc[r][p] = pmadd(xi, wp[p], acc[r][p]);
    }
  }
  for (int r = 0; r < Rows; ++r) {
    float* yr = y.data() + (r0 + r) * y.outerStride() + c0;
    for (int p = 0; p < Packets; ++p) {
      const Index n = std::min<Index>(kLanes, valid - p * kLanes);
      if (n == kLanes) {
        pstoreu(yr + p * kLanes, acc[r][p]);
      } else if (n > 0) {
        alignas(64) float lanes[kLanes];
        pstoreu(lanes, acc[r][p]);
        std::copy(lanes, lanes + n, yr + p * kLanes);
      }
    }
  }
}

// Rows rows of x from r0 against every output column: chunks of Packets vectors, then single
// vectors for what is left.
template <int Rows, int Packets>
void row_block(const MatRef& x, Index r0, const MatRef& wt, Eigen::Ref<Mat>& y) {
  constexpr Index width = Packets * kLanes;
  const Index out = y.cols();
  Index c0 = 0;
  for (; c0 + width <= out; c0 += width) chunk<Rows, Packets>(x, r0, wt, c0, width, y);
  for (; c0 < out; c0 += kLanes) chunk<Rows, 1>(x, r0, wt, c0, out - c0, y);
}

void row_block(const MatRef& x, Index r0, Index rows, const MatRef& wt, Eigen::Ref<Mat>& y) {
  switch (rows) {
#ifdef EIGEN_VECTORIZE_AVX512
    case 8:
      return row_block<8, 2>(x, r0, wt, y);
    case 7:
      return row_block<7, 2>(x, r0, wt, y);
    case 6:
      return row_block<6, 2>(x, r0, wt, y);
    case 5:
      return row_block<5, 2>(x, r0, wt, y);
#endif
    case 4:
      return row_block<4, 2>(x, r0, wt, y);
    case 3:
      return row_block<3, 4>(x, r0, wt, y);
    case 2:
      return row_block<2, 4>(x, r0, wt, y);
    default:
      return row_block<1, 8>(x, r0, wt, y);
  }
}

}  // namespace

Mat transposed_padded(const MatRef& w) {
  Mat t = Mat::Zero(w.cols(), w.rows() + kProductLanes);
  t.leftCols(w.rows()) = w.transpose();
  return t;
}

void multiply_streamed(const MatRef& x, const MatRef& wt, Eigen::Ref<Mat> y) {
  assert(x.cols() == wt.rows() && y.rows() == x.rows() && y.cols() <= wt.cols());
  const Index rows = x.rows(), blocks = (rows + kMaxRows - 1) / kMaxRows;
  for_each_row(blocks, Eigen::nbThreads() > 1 && rows >= kParallelRows, [&](Index b) {
    const Index r0 = b * kMaxRows;
    row_block(x, r0, std::min<Index>(kMaxRows, rows - r0), wt, y);
  });
}

}  // namespace gw::nn
