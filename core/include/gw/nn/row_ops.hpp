#pragma once

namespace gw::nn {

// Element-wise passes over rows of floats that the head runs over every (agent, mode) pair. Each
// is compiled for AVX-512, AVX2 and plain x86-64 and picks one when the program starts (the
// build targets any x86-64; Eigen's own expressions would use 4-float vectors there). The
// operations are done in the order written, so every variant gives the same bits.

// out = s · (a + b) + c
void scaled_sum_plus(float* out, const float* a, const float* b, float s, const float* c, long n);
// out = s · (a + b) · w + c
void scaled_sum_affine(float* out, const float* a, const float* b, float s, const float* w,
                       const float* c, long n);
// x = max(x + a, 0)
void add_relu(float* x, const float* a, long n);
// x = max(s · x + a, 0)
void scale_add_relu(float* x, float s, const float* a, long n);

}  // namespace gw::nn
