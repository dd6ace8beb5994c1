#include "gw/nn/streamed_product.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <string>
#include <vector>

#include "gw/nn/parallel_rows.hpp"

namespace gw::nn {

namespace {

using Eigen::Index;
constexpr Index kParallelRows = 256;

// What every kernel variant reads and writes: y [rows, out] = x [rows, in] · wt [in, ≥ out].
struct Operands {
  const float* x;
  long x_stride;
  const float* wt;
  long wt_stride;
  float* y;
  long y_stride;
  long in, out;
};

}  // namespace

// Each variant in a namespace of its own, its functions compiled for its instruction set only.
namespace avx512 {
#define GW_TARGET __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,avx2,fma")))
#define GW_VEC __m512
#define GW_LANES 16
#define GW_MAX_ROWS 8
#define GW_ZERO() _mm512_setzero_ps()
#define GW_SET1(x) _mm512_set1_ps(x)
#define GW_LOAD(p) _mm512_loadu_ps(p)
#define GW_STORE(p, v) _mm512_storeu_ps(p, v)
#define GW_MADD(a, b, c) _mm512_fmadd_ps(a, b, c)
#include "streamed_kernel.inc"
#undef GW_VEC
#undef GW_LANES
#undef GW_MAX_ROWS
#undef GW_ZERO
#undef GW_SET1
#undef GW_LOAD
#undef GW_STORE
#undef GW_MADD
#undef GW_TARGET
}  // namespace avx512

namespace avx2 {
#define GW_TARGET __attribute__((target("avx2,fma")))
#define GW_VEC __m256
#define GW_LANES 8
#define GW_MAX_ROWS 4
#define GW_ZERO() _mm256_setzero_ps()
#define GW_SET1(x) _mm256_set1_ps(x)
#define GW_LOAD(p) _mm256_loadu_ps(p)
#define GW_STORE(p, v) _mm256_storeu_ps(p, v)
#define GW_MADD(a, b, c) _mm256_fmadd_ps(a, b, c)
#include "streamed_kernel.inc"
#undef GW_VEC
#undef GW_LANES
#undef GW_MAX_ROWS
#undef GW_ZERO
#undef GW_SET1
#undef GW_LOAD
#undef GW_STORE
#undef GW_MADD
#undef GW_TARGET
}  // namespace avx2

namespace sse2 {
#define GW_TARGET
#define GW_VEC __m128
#define GW_LANES 4
#define GW_MAX_ROWS 4
#define GW_ZERO() _mm_setzero_ps()
#define GW_SET1(x) _mm_set1_ps(x)
#define GW_LOAD(p) _mm_loadu_ps(p)
#define GW_STORE(p, v) _mm_storeu_ps(p, v)
#define GW_MADD(a, b, c) _mm_add_ps(_mm_mul_ps(a, b), c)
#include "streamed_kernel.inc"
#undef GW_VEC
#undef GW_LANES
#undef GW_MAX_ROWS
#undef GW_ZERO
#undef GW_SET1
#undef GW_LOAD
#undef GW_STORE
#undef GW_MADD
#undef GW_TARGET
}  // namespace sse2

namespace {

struct Variant {
  void (*rows_from)(const Operands&, float*, long, long);
  Index max_rows;
};

Variant variant_of(ProductKernel k) {
  switch (k) {
    case ProductKernel::Avx512:
      return {avx512::rows_from, 8};
    case ProductKernel::Avx2:
      return {avx2::rows_from, 4};
    case ProductKernel::Sse2:
      break;
  }
  return {sse2::rows_from, 4};
}

ProductKernel best_kernel() {
  __builtin_cpu_init();  // in case this runs before the constructors that would do it
  ProductKernel best = ProductKernel::Sse2;
  for (const ProductKernel k : {ProductKernel::Avx2, ProductKernel::Avx512}) {
    if (cpu_supports(k)) best = k;
  }
  if (const char* asked = std::getenv("GW_PRODUCT_KERNEL")) {
    for (const ProductKernel k :
         {ProductKernel::Sse2, ProductKernel::Avx2, ProductKernel::Avx512}) {
      if (to_string(k) == asked && cpu_supports(k)) return k;
    }
  }
  return best;
}

ProductKernel& chosen() {
  static ProductKernel k = best_kernel();
  return k;
}

}  // namespace

std::string_view to_string(ProductKernel k) {
  switch (k) {
    case ProductKernel::Avx512:
      return "avx512";
    case ProductKernel::Avx2:
      return "avx2";
    case ProductKernel::Sse2:
      break;
  }
  return "sse2";
}

bool cpu_supports(ProductKernel k) {
  switch (k) {
    case ProductKernel::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
    case ProductKernel::Avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case ProductKernel::Sse2:
      break;
  }
  return true;
}

ProductKernel product_kernel() {
  return chosen();
}

void set_product_kernel(ProductKernel k) {
  assert(cpu_supports(k));
  chosen() = k;
}

Mat transposed_padded(const MatRef& w) {
  // At least kProductLanes of padding, and rows a whole number of cache lines long, so that every
  // row starts on a cache line (Eigen's heap blocks do, see core/CMakeLists.txt).
  const Index pad = kProductLanes + (kProductLanes - w.rows() % kProductLanes) % kProductLanes;
  Mat t = Mat::Zero(w.cols(), w.rows() + pad);
  t.leftCols(w.rows()) = w.transpose();
  return t;
}

void multiply_streamed(const MatRef& x, const MatRef& wt, Eigen::Ref<Mat> y) {
  assert(x.cols() == wt.rows() && y.rows() == x.rows() && y.cols() <= wt.cols());
  const Variant v = variant_of(chosen());
  const Operands o{x.data(),
                   static_cast<long>(x.outerStride()),
                   wt.data(),
                   static_cast<long>(wt.outerStride()),
                   y.data(),
                   static_cast<long>(y.outerStride()),
                   static_cast<long>(x.cols()),
                   static_cast<long>(y.cols())};
  const Index rows = x.rows(), blocks = (rows + v.max_rows - 1) / v.max_rows;
  for_each_row(blocks, Eigen::nbThreads() > 1 && rows >= kParallelRows, [&](Index b) {
    // Each thread's room for a block of x, kept: steady-state replans do not allocate.
    thread_local std::vector<float> packed;
    const auto need = static_cast<std::size_t>(v.max_rows * x.cols());
    if (packed.size() < need) packed.resize(need);
    const Index r0 = b * v.max_rows;
    v.rows_from(o, packed.data(), static_cast<long>(r0),
                static_cast<long>(std::min<Index>(v.max_rows, rows - r0)));
  });
}

}  // namespace gw::nn
