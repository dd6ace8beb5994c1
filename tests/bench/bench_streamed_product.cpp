// The streamed product (gw/nn/streamed_product.hpp) against Eigen's row-by-row matrix-vector
// products and its blocked product, on the shapes a replan multiplies (not a test):
// build/tests/gwnn_bench.

#include <benchmark/benchmark.h>

#include "gw/nn/streamed_product.hpp"

namespace {

using gw::nn::Mat;

struct Operands {
  Mat x, w, wt, y;
  Operands(Eigen::Index rows, Eigen::Index in, Eigen::Index out)
      : x((Eigen::setNbThreads(1), Mat::Random(rows, in))),
        w(Mat::Random(out, in)),
        wt(gw::nn::transposed_padded(w)),
        y(rows, out) {}
};

void set_counters(benchmark::State& state, const Operands& o) {
  const double flops = 2.0 * static_cast<double>(o.x.rows() * o.x.cols() * o.w.rows());
  state.counters["GFLOP/s"] =
      benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

void Streamed(benchmark::State& state) {
  Operands o(state.range(0), state.range(1), state.range(2));
  for (auto _ : state) {
    gw::nn::multiply_streamed(o.x, o.wt, o.y);
    benchmark::DoNotOptimize(o.y.data());
  }
  set_counters(state, o);
}

void RowByRow(benchmark::State& state) {
  Operands o(state.range(0), state.range(1), state.range(2));
  for (auto _ : state) {
    for (Eigen::Index r = 0; r < o.x.rows(); ++r)
      o.y.row(r).transpose().noalias() = o.w * o.x.row(r).transpose();
    benchmark::DoNotOptimize(o.y.data());
  }
  set_counters(state, o);
}

void Blocked(benchmark::State& state) {
  Operands o(state.range(0), state.range(1), state.range(2));
  for (auto _ : state) {
    o.y.noalias() = o.x * o.w.transpose();
    benchmark::DoNotOptimize(o.y.data());
  }
  set_counters(state, o);
}

void Shapes(benchmark::internal::Benchmark* b) {
  for (int rows : {1, 4, 8, 16, 64, 384}) {
    b->Args({rows, 256, 256});
    b->Args({rows, 768, 768});
  }
  b->Args({64, 256, 512});
  b->Args({384, 256, 512});
}

}  // namespace

BENCHMARK(Streamed)->Apply(Shapes);
BENCHMARK(RowByRow)->Apply(Shapes);
BENCHMARK(Blocked)->Apply(Shapes);
BENCHMARK_MAIN();
