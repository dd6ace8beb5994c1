#pragma once

#include <string_view>

#include "gw/nn/tensor.hpp"

namespace gw::nn {

// Floats of padding past the last column of a transposed_padded weight: the widest vector of any
// kernel variant (AVX-512), whatever the build's own target.
inline constexpr Eigen::Index kProductLanes = 16;

// Wᵀ of a [out, in] weight as [in, out + kProductLanes], the extra columns zero, so that the
// kernel can load whole vectors at the last column of any block.
Mat transposed_padded(const MatRef& w);

// y = x wt, y sized [x.rows(), out] by the caller, wt = Wᵀ or any block of a transposed_padded
// matrix (the kernel reads each row of wt in whole vectors, up to kProductLanes − 1 floats past
// its last column). Blocks of rows of x (up to eight) stream wt once with the outputs held in
// registers: no repacking of the weight and no heap allocation, which a blocked matrix product
// needs (gwnn_bench: at 8 rows of 256 inputs about 4× Eigen's rate, at 384 rows about the same).
// Row blocks are shared among Eigen::nbThreads() threads for large x.
void multiply_streamed(const MatRef& x, const MatRef& wt, Eigen::Ref<Mat> y);

// The kernel is chosen when the program starts, for the CPU it runs on (the build itself targets
// any x86-64): AVX-512, AVX2 with FMA, or SSE2. GW_PRODUCT_KERNEL=sse2|avx2|avx512 in the
// environment asks for one (ignored when the CPU lacks it).
enum class ProductKernel { Sse2, Avx2, Avx512 };
std::string_view to_string(ProductKernel k);
ProductKernel product_kernel();
bool cpu_supports(ProductKernel k);
// For tests and benchmarks: use `k` from now on (the CPU must support it).
void set_product_kernel(ProductKernel k);

}  // namespace gw::nn
