#include "gw/nn/row_ops.hpp"

namespace gw::nn {

// One clone per instruction set, chosen by the loader (an ifunc) for the CPU at hand.
#define GW_ROW_OP __attribute__((target_clones("avx512f", "avx2", "default")))

GW_ROW_OP void scaled_sum_plus(float* out, const float* a, const float* b, float s, const float* c,
                               long n) {
  for (long i = 0; i < n; ++i) out[i] = s * (a[i] + b[i]) + c[i];
}

GW_ROW_OP void scaled_sum_affine(float* out, const float* a, const float* b, float s,
                                 const float* w, const float* c, long n) {
  for (long i = 0; i < n; ++i) out[i] = s * (a[i] + b[i]) * w[i] + c[i];
}

GW_ROW_OP void add_relu(float* x, const float* a, long n) {
  for (long i = 0; i < n; ++i) {
    const float v = x[i] + a[i];
    x[i] = v > 0.0f ? v : 0.0f;
  }
}

GW_ROW_OP void scale_add_relu(float* x, float s, const float* a, long n) {
  for (long i = 0; i < n; ++i) {
    const float v = s * x[i] + a[i];
    x[i] = v > 0.0f ? v : 0.0f;
  }
}

#undef GW_ROW_OP

}  // namespace gw::nn
