#pragma once

#include <Eigen/Core>

namespace gw::nn {

// Runs f(i) for i in [0, n), shared among Eigen::nbThreads() threads when `parallel`. The
// sequential case does not enter an OpenMP region at all: a region with a false `if` clause still
// costs about two microseconds, a fair share of a small replan.
template <typename Index, typename F>
void for_each_row(Index n, bool parallel, F&& f) {
  if (parallel) {
#pragma omp parallel for num_threads(Eigen::nbThreads()) schedule(static)
    for (Index i = 0; i < n; ++i) f(i);
  } else {
    for (Index i = 0; i < n; ++i) f(i);
  }
}

}  // namespace gw::nn
