#pragma once

#include "gw/nn/tensor.hpp"

namespace gw::nn {

// Floats per vector register of the product kernel.
inline constexpr Eigen::Index kProductLanes = Eigen::internal::packet_traits<float>::size;

// Wᵀ of a [out, in] weight as [in, out + kProductLanes], the extra columns zero, so that the
// kernel can load whole vectors at the last column of any block.
Mat transposed_padded(const MatRef& w);

// y = x wt, y sized [x.rows(), out] by the caller, wt = Wᵀ or any block of a transposed_padded
// matrix (the kernel reads each row of wt in whole vectors, up to kProductLanes − 1 floats past
// its last column). Blocks of rows of x (up to eight) stream wt once with
// the outputs held in registers: no repacking of the weight and no heap allocation, which a
// blocked matrix product needs (gwnn_bench: at 8 rows of 256 inputs about 4× Eigen's rate, at 384
// rows about the same). Row blocks are shared among Eigen::nbThreads() threads for large x.
void multiply_streamed(const MatRef& x, const MatRef& wt, Eigen::Ref<Mat> y);

}  // namespace gw::nn
