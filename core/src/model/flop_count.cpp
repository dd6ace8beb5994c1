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
                    int selected_rows, bool queries_f_plus_mode) {
  const double C = a.C, K = s.K, N = agents, R = selected_rows, Me = a.M_ego, M = a.M, T = a.T,
               L = a.L;
  double f = 0;
  if (s.graph == GraphStructure::Full) f += attention(K, K, C);
  f += attention(Me, K, C);  // ECIG cross-attention
  // GRU: history encoders, W_ih on [ego, neighbour mean] per step and on the map once, W_hh.
  f += L * (gemm(1, 7, C) + gemm(K, 7, C) + gemm(1, 2 * C, 3 * C) + gemm(1, C, 3 * C));
  f += gemm(1, C, 3 * C);
  f += attention(1, Me + K, C);  // c_int
  // rel MLP, phi_a (its c_int half once), phi_e
  f += gemm(K, C + 2, C) + gemm(K, C, C) + gemm(K, C, C) + gemm(1, C, C) + gemm(K, C, C);
  f += 2 * gemm(1, C, C);
  // W_tgt (its [mean Q~_ego, M] half once), the flow condition
  f += gemm(R, C, C) + gemm(1, 2 * C, C) + gemm(R, C, C) + gemm(1, 3 * C, C);
  const double evals = s.S * (s.solver == Solver::Heun ? 2.0 : 1.0);
  f += evals * (2 * gemm(1, C, C) + gemm(R, C, C) + gemm(R, C, C));  // velocity field
  f += gemm(R, C, C);                                                // phi_c on selected rows
  // The first layers of f_imp and the motion head on Q'_motion: per agent when the queries are
  // f_n + mode query m (the mode half is computed at load), else per (agent, mode) pair.
  f += gemm(queries_f_plus_mode ? N : N * M, C, 2 * C) + (queries_f_plus_mode ? gemm(N, C, M) : 0);
  f += gemm(R - 1, C, C) + gemm(1, C, C) + gemm(N * M, C, 1);  // W_i, f_ego parts of f_imp; out
  f += gemm(N * M, C, 1 + 2 * T);                              // motion head's second layer
  f += gemm(Me, C, C) + gemm(Me, C, 1 + 2 * T);                // plan head
  // The planning queries over the selected agents' alpha-weighted modes and w_ego.
  if (a.plan_attends_motion) f += attention(Me, (R - 1) * M + 1, C);
  if (a.plan_score_head) f += gemm(Me, C, C) + gemm(Me, C, 1);
  return f;
}

}  // namespace gw::model
