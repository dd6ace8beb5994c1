// One variant of the streamed product kernel, included by streamed_product.cpp once per
// instruction set, in a namespace of its own. Before including, define:
//   GW_TARGET           the function attribute that compiles for the set (empty: the build's)
//   GW_VEC              the vector type (__m512, __m256, __m128)
//   GW_LANES            floats per vector
//   GW_MAX_ROWS         rows per block (the register file: 8 with 32 registers, 4 with 16)
//   GW_SET1(x)          broadcast, GW_LOAD(p) / GW_STORE(p, v) unaligned, GW_ZERO()
//   GW_MADD(a, b, c)    a * b + c (fused where the set has FMA)
// Raw pointers only: nothing here instantiates a template shared with other translation units, so
// no code of another instruction set leaks in or out through the linker.

// Rows × (Packets · GW_LANES) outputs from column c0 (of which `valid` are stored), summed over
// the whole input dimension. At least eight independent sums keep both FMA pipes busy through
// the FMA latency.
// `xp` holds the block's rows of x interleaved, [in][Rows]: one pointer walks them all, which
// leaves the general registers to the loop (eight row pointers would spill).
template <int Rows, int Packets>
GW_TARGET static void chunk(const Operands& o, const float* xp, long r0, long c0, long valid) {
  GW_VEC acc[Rows][Packets];
  for (int r = 0; r < Rows; ++r) {
    for (int p = 0; p < Packets; ++p) acc[r][p] = GW_ZERO();
  }
  const float* w = o.wt + c0;
  for (long i = 0; i < o.in; ++i, w += o.wt_stride, xp += Rows) {
    GW_VEC wp[Packets];
    for (int p = 0; p < Packets; ++p) wp[p] = GW_LOAD(w + p * GW_LANES);
    for (int r = 0; r < Rows; ++r) {
      const GW_VEC xi = GW_SET1(xp[r]);
      for (int p = 0; p < Packets; ++p) acc[r][p] = GW_MADD(xi, wp[p], acc[r][p]);
    }
  }
  for (int r = 0; r < Rows; ++r) {
    float* yr = o.y + (r0 + r) * o.y_stride + c0;
    for (int p = 0; p < Packets; ++p) {
      const long n = valid - p * GW_LANES < GW_LANES ? valid - p * GW_LANES : GW_LANES;
      if (n == GW_LANES) {
        GW_STORE(yr + p * GW_LANES, acc[r][p]);
      } else if (n > 0) {
        alignas(64) float lanes[GW_LANES];
        GW_STORE(lanes, acc[r][p]);
        for (long k = 0; k < n; ++k) yr[p * GW_LANES + k] = lanes[k];
      }
    }
  }
}

// Rows rows of x from r0 against every output column: chunks of Packets vectors, then single
// vectors for what is left.
template <int Rows, int Packets>
GW_TARGET static void row_block(const Operands& o, float* xp, long r0) {
  for (long i = 0; i < o.in; ++i) {
    for (int r = 0; r < Rows; ++r) xp[i * Rows + r] = o.x[(r0 + r) * o.x_stride + i];
  }
  constexpr long width = Packets * GW_LANES;
  long c0 = 0;
  for (; c0 + width <= o.out; c0 += width) chunk<Rows, Packets>(o, xp, r0, c0, width);
  for (; c0 < o.out; c0 += GW_LANES) chunk<Rows, 1>(o, xp, r0, c0, o.out - c0);
}

// `xp` has room for GW_MAX_ROWS · in floats.
GW_TARGET static void rows_from(const Operands& o, float* xp, long r0, long rows) {
  switch (rows) {
#if GW_MAX_ROWS == 8
    case 8:
      return row_block<8, 2>(o, xp, r0);
    case 7:
      return row_block<7, 2>(o, xp, r0);
    case 6:
      return row_block<6, 2>(o, xp, r0);
    case 5:
      return row_block<5, 2>(o, xp, r0);
#endif
    case 4:
      return row_block<4, 2>(o, xp, r0);
    case 3:
      return row_block<3, 4>(o, xp, r0);
    case 2:
      return row_block<2, 4>(o, xp, r0);
    default:
      return row_block<1, 8>(o, xp, r0);
  }
}
