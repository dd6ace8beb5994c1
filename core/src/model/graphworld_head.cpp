#include "gw/model/graphworld_head.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gw/model/encoders.hpp"
#include "gw/nn/activations.hpp"

namespace gw::model {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point& t0) {
  const auto t1 = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  t0 = t1;
  return ms;
}

std::size_t at(int i) {
  return static_cast<std::size_t>(i);
}

}  // namespace

nn::Mat Trace::ecig_attn_mean(int heads) const {
  const Eigen::Index q = ecig_attn.rows() / heads;
  nn::Mat mean = nn::Mat::Zero(q, ecig_attn.cols());
  for (int h = 0; h < heads; ++h) mean += ecig_attn.middleRows(h * q, q);
  return mean / static_cast<float>(heads);
}

GraphWorldHead::GraphWorldHead(std::shared_ptr<const ModelWeights> weights)
    : w_(std::move(weights)) {
  const int C = w_->config.arch.C;
  stacked_first_layers_.resize(2 * C, C);
  stacked_first_layers_.topRows(C) = w_->f_imp.fc1.weight.leftCols(C);
  stacked_first_layers_.bottomRows(C) = w_->motion_head.fc1.weight;
}

const InferenceSettings& GraphWorldHead::effective(const ModelInputs& in,
                                                   const InferenceSettings& s) {
  if (w_->config.arch.ecig) return s;
  all_agents_ = s;
  all_agents_.strategy = NeighbourStrategy::Nearest;
  all_agents_.K = std::max(in.agents(), 1);
  return all_agents_;
}

void GraphWorldHead::replan(const ModelInputs& in, const EncodedFrame& enc,
                            const InferenceSettings& requested, Trace& tr) {
  const InferenceSettings& s = effective(in, requested);
  auto t0 = Clock::now();
  select_neighbours(in, s, tr.selection);
  tr.times.selection_ms = ms_since(t0);
  ecig(enc, s, tr);
  tr.times.ecig_ms = ms_since(t0);
  world_state(in, enc, s, tr);
  tr.times.world_ms = ms_since(t0);
  flow(s, tr);
  tr.times.flow_ms = ms_since(t0);
  decode(tr.w_steps.back(), in, enc, tr, tr.decoded);
  tr.times.decode_ms = ms_since(t0);
}

void GraphWorldHead::ecig(const EncodedFrame& enc, const InferenceSettings& s, Trace& tr) {
  const ModelWeights& w = *w_;
  const int K = s.K, C = w.config.arch.C;
  const NeighbourSelection& sel = tr.selection;
  nn::ensure(tr.f_nbr, K, C);
  for (int j = 0; j < K; ++j) {
    const int i = sel.index[at(j)];
    if (i >= 0) {
      tr.f_nbr.row(j) = enc.f.row(i);
    } else if (sel.mask[at(j)]) {
      tr.f_nbr.row(j) = enc.f_ego;  // no agent at all: the ego attends to itself
    } else {
      tr.f_nbr.row(j).setZero();
    }
  }
  if (s.graph == GraphStructure::Full) {
    w.nbr_self_attn.forward(tr.f_nbr, tr.f_nbr, sel.mask, ws_.self_attn, ws_.self_out, nullptr);
    tr.f_nbr += ws_.self_out;
    w.nbr_self_norm.forward_inplace(tr.f_nbr);
  }
  w.cross_attn.forward(enc.q_ego, tr.f_nbr, sel.mask, ws_.cross_attn, ws_.cross_out, &tr.ecig_attn);
  nn::ensure(tr.q_ego_tilde, enc.q_ego.rows(), C);
  tr.q_ego_tilde = enc.q_ego + ws_.cross_out;
  w.cross_norm.forward_inplace(tr.q_ego_tilde);
}

void GraphWorldHead::world_state(const ModelInputs& in, const EncodedFrame& enc,
                                 const InferenceSettings& s, Trace& tr) {
  const ModelWeights& w = *w_;
  const Architecture& a = w.config.arch;
  const int K = s.K, C = a.C, L = a.L, N = in.agents(), Me = a.M_ego;
  const NeighbourSelection& sel = tr.selection;
  Workspace& ws = ws_;

  // GRU world encoder over the L-frame history of the ego and its neighbours, with the map.
  // The inputs do not depend on the hidden state, so all L steps are projected through W_ih
  // in one product; only W_hh h stays sequential.
  nn::ensure(ws.gru_in, L, 3 * C);
  nn::ensure(ws.nbr_rows, K, kStateDim);
  scale_states(in.ego_hist, ws.ego_scaled);
  w.hist_ego.forward(ws.ego_scaled, ws.ego_h);
  nn::relu_inplace(ws.ego_h);
  ws.gru_in.leftCols(C) = ws.ego_h;
  ws.gru_in.rightCols(C) = enc.map_pooled.replicate(L, 1);
  for (int l = 0; l < L; ++l) {
    for (int j = 0; j < K; ++j) {
      const int i = sel.index[at(j)];
      if (i >= 0) {
        ws.nbr_rows.row(j) = in.agent_hist.block(i, l * kStateDim, 1, kStateDim);
      } else {
        ws.nbr_rows.row(j).setZero();
      }
    }
    scale_states(ws.nbr_rows, ws.nbr_scaled);
    w.hist_nbr.forward(ws.nbr_scaled, ws.nbr_h);
    nn::relu_inplace(ws.nbr_h);
    auto nbr_mean = ws.gru_in.block(l, C, 1, C);
    nbr_mean.setZero();
    float count = 0;
    for (int j = 0; j < K; ++j) {
      if (sel.mask[at(j)] && sel.index[at(j)] >= 0 && ws.nbr_rows(j, 6) > 0.5f) {
        nbr_mean += ws.nbr_h.row(j);
        count += 1;
      }
    }
    nbr_mean /= std::max(count, 1.0f);
  }
  nn::ensure(ws.gru_gi, L, 3 * C);
  ws.gru_gi.noalias() = ws.gru_in * w.gru.weight_ih.transpose();
  ws.gru_gi.rowwise() += w.gru.bias_ih;
  nn::ensure(ws.state, 1, C);
  ws.state.setZero();
  for (int l = 0; l < L; ++l) {
    w.gru.step(ws.gru_gi.row(l), ws.state, ws.gru_gh, ws.state_next);
    ws.state.swap(ws.state_next);
  }
  tr.gru_state = ws.state.row(0);

  // c_int = LN(s_t + CrossAttn(s_t, Q~_ego ∪ F_nbr)).
  nn::ensure(ws.kv, Me + K, C);
  ws.kv.topRows(Me) = tr.q_ego_tilde;
  ws.kv.bottomRows(K) = tr.f_nbr;
  ws.key_valid.assign(at(Me), 1);
  ws.key_valid.insert(ws.key_valid.end(), sel.mask.begin(), sel.mask.end());
  w.int_attn.forward(ws.state, ws.kv, ws.key_valid, ws.int_attn, ws.int_out, &tr.int_attn);
  nn::ensure(ws.c_int, 1, C);
  ws.c_int = ws.state + ws.int_out;
  w.int_norm.forward_inplace(ws.c_int);
  tr.c_int = ws.c_int.row(0);

  // w_i = f_i + phi_a(c_int, MLP([f_i, p_i - p_ego])); w_ego = f_ego + phi_e(c_int).
  nn::ensure(ws.rel_in, K, C + 2);
  ws.rel_in.leftCols(C) = tr.f_nbr;
  for (int j = 0; j < K; ++j) {
    const int i = sel.index[at(j)];
    ws.rel_in(j, C) = i >= 0 ? in.x(i) * kInvPosScale : 0.0f;
    ws.rel_in(j, C + 1) = i >= 0 ? in.y(i) * kInvPosScale : 0.0f;
  }
  w.rel_mlp.forward(ws.rel_in, ws.rel_hidden, ws.rel);
  nn::ensure(ws.phi_in, K, 2 * C);
  ws.phi_in.leftCols(C) = ws.c_int.replicate(K, 1);
  ws.phi_in.rightCols(C) = ws.rel;
  w.phi_a.forward(ws.phi_in, ws.phi_a_hidden, ws.phi_out);
  nn::ensure(tr.w_cur, N + 1, C);
  tr.w_cur.setZero();
  tr.row_mask.assign(at(N + 1), 0);
  for (int j = 0; j < K; ++j) {
    const int i = sel.index[at(j)];
    if (i < 0 || !sel.mask[at(j)]) continue;
    tr.w_cur.row(i) = tr.f_nbr.row(j) + ws.phi_out.row(j);
    tr.row_mask[at(i)] = 1;
  }
  w.phi_e.forward(ws.c_int, ws.phi_e_hidden, ws.phi_e_out);
  tr.w_cur.row(N) = enc.f_ego + ws.phi_e_out.row(0);
  tr.row_mask[at(N)] = 1;
  ws.active_rows.clear();
  for (int r = 0; r <= N; ++r) {
    if (tr.row_mask[at(r)]) ws.active_rows.push_back(r);
  }

  // W_tgt = phi_tgt([mean_m Q_motion, mean_m Q~_ego, M]) on the selected rows only.
  nn::ensure(ws.qe_bar, C);
  ws.qe_bar = tr.q_ego_tilde.colwise().sum() / static_cast<float>(Me);
  const nn::Vec& qe_bar = ws.qe_bar;
  const auto R = static_cast<Eigen::Index>(ws.active_rows.size());
  nn::ensure(ws.tgt_in, R, 3 * C);
  for (Eigen::Index k = 0; k < R; ++k) {
    const int r = ws.active_rows[static_cast<std::size_t>(k)];
    if (r < N) {
      ws.tgt_in.block(k, 0, 1, C) =
          enc.q_motion.middleRows(r * a.M, a.M).colwise().sum() / static_cast<float>(a.M);
    } else {
      ws.tgt_in.block(k, 0, 1, C) = qe_bar;
    }
    ws.tgt_in.block(k, C, 1, C) = qe_bar;
    ws.tgt_in.block(k, 2 * C, 1, C) = enc.map_pooled;
  }
  w.phi_tgt.forward(ws.tgt_in, ws.tgt_hidden, ws.tgt_out);
  nn::ensure(tr.w_tgt, N + 1, C);
  tr.w_tgt.setZero();
  for (Eigen::Index k = 0; k < R; ++k)
    tr.w_tgt.row(ws.active_rows[static_cast<std::size_t>(k)]) = ws.tgt_out.row(k);

  // Flow condition from mean Q~_ego, mean F_nbr (over the keys) and M.
  nn::ensure(ws.cond_in, 1, 3 * C);
  auto fn_mean = ws.cond_in.block(0, C, 1, C);
  fn_mean.setZero();
  float keys = 0;
  for (int j = 0; j < K; ++j) {
    if (sel.mask[at(j)]) {
      fn_mean += tr.f_nbr.row(j);
      keys += 1;
    }
  }
  fn_mean /= std::max(keys, 1.0f);
  ws.cond_in.block(0, 0, 1, C) = qe_bar;
  ws.cond_in.block(0, 2 * C, 1, C) = enc.map_pooled;
  w.cond_proj.forward(ws.cond_in, ws.cond_out);
  tr.flow_cond = ws.cond_out.row(0);
}

void GraphWorldHead::velocity_field(const nn::Mat& wstate, float t, const Trace& tr, nn::Mat& v) {
  const ModelWeights& w = *w_;
  Workspace& ws = ws_;
  const int C = w.config.arch.C, half = C / 2;
  nn::ensure(ws.time_in, 1, C);
  for (int j = 0; j < half; ++j) {
    const float ang = t * w.time_freqs[j];
    ws.time_in(0, j) = std::sin(ang);
    ws.time_in(0, half + j) = std::cos(ang);
  }
  w.time_proj.forward(ws.time_in, ws.time_out);
  nn::ensure(ws.g, C);
  ws.g = ws.time_out.row(0) + tr.flow_cond;
  // fc1([w_r, g]) = W_a w_r + (W_b g + b): the second term is the same for every row.
  const nn::Linear& fc1 = w.velocity.fc1;
  nn::ensure(ws.v_shared, C);
  ws.v_shared.transpose().noalias() = fc1.weight.rightCols(C) * ws.g.transpose();
  ws.v_shared += fc1.bias;
  const auto R = static_cast<Eigen::Index>(ws.active_rows.size());
  nn::ensure(ws.w_active, R, C);
  for (Eigen::Index k = 0; k < R; ++k)
    ws.w_active.row(k) = wstate.row(ws.active_rows[static_cast<std::size_t>(k)]);
  nn::ensure(ws.v_hidden, R, C);
  nn::multiply_transposed(ws.w_active, fc1.weight.leftCols(C), ws.v_hidden);
  ws.v_hidden.rowwise() += ws.v_shared;
  nn::relu_inplace(ws.v_hidden);
  w.velocity.fc2.forward(ws.v_hidden, ws.v_out);
  nn::ensure(v, wstate.rows(), C);
  v.setZero();
  for (Eigen::Index k = 0; k < R; ++k)
    v.row(ws.active_rows[static_cast<std::size_t>(k)]) = ws.v_out.row(k);
}

void GraphWorldHead::flow(const InferenceSettings& s, Trace& tr) {
  const int S = s.S;
  const double dt = 1.0 / S;
  const auto dtf = static_cast<float>(dt);
  tr.w_steps.resize(at(S + 1));
  tr.v_steps.resize(at(S));
  tr.w_steps[0] = tr.w_cur;
  for (int k = 0; k < S; ++k) {
    const double t = k * dt;
    const nn::Mat& wk = tr.w_steps[at(k)];
    nn::Mat& v = tr.v_steps[at(k)];
    if (!w_->config.arch.wscp) {
      nn::ensure(v, wk.rows(), wk.cols());
      v.setZero();
      tr.w_steps[at(k + 1)] = wk;
      continue;
    }
    velocity_field(wk, static_cast<float>(t), tr, v);
    if (s.solver == Solver::Heun) {
      nn::ensure(ws_.predicted, wk.rows(), wk.cols());
      ws_.predicted = wk + dtf * v;
      velocity_field(ws_.predicted, static_cast<float>(t + dt), tr, ws_.v2);
      v = 0.5f * (v + ws_.v2);
    }
    nn::Mat& next = tr.w_steps[at(k + 1)];
    nn::ensure(next, wk.rows(), wk.cols());
    next = wk + dtf * v;
  }
}

void GraphWorldHead::decode(const nn::Mat& wstate, const ModelInputs& in, const EncodedFrame& enc,
                            const Trace& tr, Decoded& out) {
  const ModelWeights& w = *w_;
  Workspace& ws = ws_;
  const Architecture& a = w.config.arch;
  const int N = in.agents(), M = a.M, C = a.C, T = a.T;

  // Q'_motion = LN(Q_motion + phi_c(W_i)); phi_c(0) is its bias for every unselected agent.
  nn::ensure(ws.phi_c_rows, N, C);
  ws.phi_c_rows.rowwise() = w.phi_c.bias;
  const auto R = static_cast<Eigen::Index>(ws.active_rows.size());
  nn::ensure(ws.phi_c_in, R, C);
  Eigen::Index agents_active = 0;
  for (int r : ws.active_rows) {
    if (r < N) ws.phi_c_in.row(agents_active++) = wstate.row(r);
  }
  w.phi_c.forward(ws.phi_c_in.topRows(agents_active), ws.phi_c_out);
  for (Eigen::Index k = 0; k < agents_active; ++k)
    ws.phi_c_rows.row(ws.active_rows[static_cast<std::size_t>(k)]) = ws.phi_c_out.row(k);
  nn::ensure(out.q_motion_prime, N * M, C);
  // Viewed as [N, M * C], mode m of every agent is the column block m * C.
  const nn::ConstMatMap qm(enc.q_motion.data(), N, M * C);
  nn::MatMap qp(out.q_motion_prime.data(), N, M * C);
#pragma omp parallel for num_threads(Eigen::nbThreads()) if (Eigen::nbThreads() > 1 && \
                                                             N * M >= 2048)
  for (int m = 0; m < M; ++m) qp.middleCols(m * C, C) = qm.middleCols(m * C, C) + ws.phi_c_rows;
  w.motion_norm.forward_inplace(out.q_motion_prime);

  // One product serves both consumers of Q'_motion: Z = Q' [W_imp,a; W_motion,1]ᵀ. f_imp's first
  // layer on [Q' + W_i, f_ego] is Z_imp + W_i W_imp,aᵀ (non-zero only for selected agents) plus
  // W_imp,b f_ego + b, computed once; the motion head's first layer on α ⊙ Q' is α ⊙ Z_motion + b.
  const nn::Linear& fc1 = w.f_imp.fc1;
  nn::ensure(ws.imp_shared, C);
  ws.imp_shared.transpose().noalias() = fc1.weight.rightCols(C) * enc.f_ego.transpose();
  ws.imp_shared += fc1.bias;
  const nn::Vec& shared = ws.imp_shared;
  nn::ensure(ws.fused, N * M, 2 * C);
  ws.fused.noalias() = out.q_motion_prime * stacked_first_layers_.transpose();
  for (Eigen::Index k = 0; k < agents_active; ++k) {
    const int n = ws.active_rows[static_cast<std::size_t>(k)];
    nn::ensure(ws.correction, C);
    ws.correction.transpose().noalias() = fc1.weight.leftCols(C) * wstate.row(n).transpose();
    for (int m = 0; m < M; ++m) ws.fused.block(n * M + m, 0, 1, C) += ws.correction;
  }
  const int threads = Eigen::nbThreads();
  const bool parallel = threads > 1 && N * M >= 2048;
  auto imp_hidden = ws.fused.leftCols(C);
#pragma omp parallel for num_threads(threads) if (parallel)
  for (int r = 0; r < N * M; ++r) imp_hidden.row(r) = (imp_hidden.row(r) + shared).cwiseMax(0.0f);
  nn::ensure(ws.imp_out, N * M, 1);
  ws.imp_out.noalias() = imp_hidden * w.f_imp.fc2.weight.transpose();
  nn::ensure(out.alpha, N, M);
  const float b2 = w.f_imp.fc2.bias[0];
#pragma omp parallel for num_threads(threads) if (parallel)
  for (int r = 0; r < N * M; ++r) out.alpha.data()[r] = nn::sigmoid(ws.imp_out(r, 0) + b2);
  if (!a.wscp) out.alpha.setOnes();

  // Motion head on alpha ⊙ Q'_motion.
  auto motion_hidden = ws.fused.rightCols(C);
  const nn::Vec& motion_b1 = w.motion_head.fc1.bias;
#pragma omp parallel for num_threads(threads) if (parallel)
  for (int r = 0; r < N * M; ++r) {
    motion_hidden.row(r) = (out.alpha.data()[r] * motion_hidden.row(r) + motion_b1).cwiseMax(0.0f);
  }
  nn::ensure(ws.motion_out, N * M, w.motion_head.fc2.out());
  ws.motion_out.noalias() = motion_hidden * w.motion_head.fc2.weight.transpose();
  ws.motion_out.rowwise() += w.motion_head.fc2.bias;
  nn::ensure(out.motion_logits, N, M);
  nn::ensure(out.motion_traj, N * M, 2 * T);
  const int vcol = (a.L - 1) * kStateDim + 4;  // current vx, vy in the history rows
  const bool prior = a.velocity_prior;
#pragma omp parallel for num_threads(threads) if (parallel)
  for (int r = 0; r < N * M; ++r) {
    const int n = r / M;
    out.motion_logits.data()[r] = ws.motion_out(r, 0);
    for (int k = 0; k < T; ++k) {
      out.motion_traj(r, 2 * k) = kTrajScale * ws.motion_out(r, 1 + 2 * k) + in.x(n);
      out.motion_traj(r, 2 * k + 1) = kTrajScale * ws.motion_out(r, 2 + 2 * k) + in.y(n);
      if (prior) {
        const float t = a.step_seconds * static_cast<float>(k + 1);
        out.motion_traj(r, 2 * k) += in.agent_hist(n, vcol) * t;
        out.motion_traj(r, 2 * k + 1) += in.agent_hist(n, vcol + 1) * t;
      }
    }
  }
  out.motion_prob = out.motion_logits;
  nn::softmax_rows(out.motion_prob);

  // Ego plans from Q'_plan = Q~_ego + w_ego.
  out.q_plan = tr.q_ego_tilde.rowwise() + wstate.row(N);
  w.plan_head.forward(out.q_plan, ws.plan_hidden, ws.plan_out);
  ws.plan_logits = ws.plan_out.col(0).transpose();
  out.plan_logits = ws.plan_logits.row(0);
  nn::softmax_rows(ws.plan_logits);
  out.plan_prob = ws.plan_logits.row(0);
  out.plan_traj = kTrajScale * ws.plan_out.rightCols(2 * T);
  if (prior) {
    for (int k = 0; k < T; ++k) {
      const float t = a.step_seconds * static_cast<float>(k + 1);
      out.plan_traj.col(2 * k).array() += in.ego_hist(a.L - 1, 4) * t;
      out.plan_traj.col(2 * k + 1).array() += in.ego_hist(a.L - 1, 5) * t;
    }
  }
  Eigen::Index best = 0;
  out.plan_prob.maxCoeff(&best);
  out.chosen_mode = static_cast<int>(best);
}

void GraphWorldHead::probe(const Trace& tr, const ModelInputs& in, const EncodedFrame& enc, float t,
                           nn::Mat& w_t, Decoded& out) {
  const int S = static_cast<int>(tr.w_steps.size()) - 1;
  const float tc = std::clamp(t, 0.0f, 1.0f);
  const int k = std::min(static_cast<int>(tc * S), S - 1);
  const float u = tc * S - k;
  w_t = (1 - u) * tr.w_steps[at(k)] + u * tr.w_steps[at(k + 1)];
  ws_.active_rows.clear();
  for (std::size_t r = 0; r < tr.row_mask.size(); ++r) {
    if (tr.row_mask[r]) ws_.active_rows.push_back(static_cast<int>(r));
  }
  decode(w_t, in, enc, tr, out);
}

}  // namespace gw::model
