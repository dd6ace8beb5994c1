#include "gw/model/flop_count.hpp"

namespace gw::model {

namespace {

// y[rows, out] = x[rows, in] W^T
double gemm(double rows, double in, double out) {
  return 2.0 * rows * in * out;
}

double attention(double nq, double nk, double C) {
  return gemm(nq, C, C) + 2 * gemm(nk, C, C) + 2 * gemm(nq, C, nk) + gemm(nq, C, C);
}

}  // namespace

double replan_flops(const Architecture& a, const InferenceSettings& s, int agents,
                    int selected_rows) {
  const double C = a.C, K = s.K, N = agents, R = selected_rows, Me = a.M_ego, M = a.M, T = a.T,
               L = a.L;
  double f = 0;
  if (s.graph == GraphStructure::Full) f += attention(K, K, C);
  f += attention(Me, K, C);  // ECIG cross-attention
  f += L * (gemm(1, 7, C) + gemm(K, 7, C) + gemm(1, 3 * C, 3 * C) + gemm(1, C, 3 * C));  // GRU
  f += attention(1, Me + K, C);                                                          // c_int
  f += gemm(K, C + 2, C) + gemm(K, C, C) + gemm(K, 2 * C, C) + gemm(K, C, C) + 2 * gemm(1, C, C);
  f += gemm(R, 3 * C, C) + gemm(R, C, C) + gemm(1, 3 * C, C);  // W_tgt, condition
  const double evals = s.S * (s.solver == Solver::Heun ? 2.0 : 1.0);
  f += evals * (2 * gemm(1, C, C) + gemm(R, C, C) + gemm(R, C, C));  // velocity field
  f += gemm(R, C, C);                                                // phi_c on selected rows
  f += gemm(1, C, C) + gemm(N * M, C, C) + gemm(N * M, C, 1);        // f_imp
  f += gemm(N * M, C, C) + gemm(N * M, C, 1 + 2 * T);                // motion head
  f += gemm(Me, C, C) + gemm(Me, C, 1 + 2 * T);                      // plan head
  return f;
}

}  // namespace gw::model
