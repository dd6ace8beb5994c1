#include "gw/model/graphworld_head.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gw/model/encoders.hpp"
#include "gw/nn/activations.hpp"
#include "gw/nn/parallel_rows.hpp"
#include "gw/nn/row_ops.hpp"
#include "gw/nn/streamed_product.hpp"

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
  nn::Mat stacked(2 * C, C);  // S: f_imp.fc1 (its Q' half) over heads.motion.fc1
  stacked.topRows(C) = w_->f_imp.fc1.weight.leftCols(C);
  stacked.bottomRows(C) = w_->motion_head.fc1.weight;
  const nn::LayerNorm& norm = w_->motion_norm;
  const nn::Mat stacked_gamma = stacked * norm.weight.asDiagonal();
  stacked_beta_ = (stacked * norm.bias.transpose()).transpose();
  modes_centred_ = w_->mode_queries;
  const auto M = modes_centred_.rows();
  modes_sq_.resize(M);
  for (Eigen::Index m = 0; m < M; ++m) {
    auto row = modes_centred_.row(m);
    row.array() -= row.mean();
    modes_sq_[m] = row.squaredNorm();
  }
  modes_projected_ = modes_centred_ * stacked_gamma.transpose();
  stacked_gamma_t_ = nn::transposed_padded(stacked_gamma);
  modes_centred_t_ = nn::transposed_padded(modes_centred_);
  stacked_first_layers_t_ = nn::transposed_padded(stacked);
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
  gru_world_encoder(in, enc, s, tr);
  interaction_context(s, tr);
  current_world_state(in, enc, s, tr);
  target_world_state(in, enc, tr);
  flow_condition(enc, s, tr);
}

void GraphWorldHead::gru_world_encoder(const ModelInputs& in, const EncodedFrame& enc,
                                       const InferenceSettings& s, Trace& tr) {
  const ModelWeights& w = *w_;
  const int K = s.K, C = w.config.arch.C, L = w.config.arch.L;
  const NeighbourSelection& sel = tr.selection;
  Workspace& ws = ws_;

  // GRU world encoder over the L-frame history of the ego and its neighbours, with the map.
  // The inputs do not depend on the hidden state, so all L steps are projected through W_ih
  // in one product; only W_hh h stays sequential. The map third of the input is the same at every
  // step and goes through W_ih once.
  nn::ensure(ws.gru_in, L, 2 * C);
  nn::ensure(ws.nbr_rows, K, kStateDim);
  scale_states(in.ego_hist, ws.ego_scaled);
  w.hist_ego.forward(ws.ego_scaled, ws.ego_h);
  nn::relu_inplace(ws.ego_h);
  ws.gru_in.leftCols(C) = ws.ego_h;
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
  const nn::Mat& wih_t = w.gru.weight_ih_t;
  nn::ensure(ws.gru_map, 1, 3 * C);
  nn::multiply_streamed(nn::ConstMatMap(enc.map_pooled.data(), 1, C), wih_t.bottomRows(C),
                        ws.gru_map);
  ws.gru_map += w.gru.bias_ih;
  nn::ensure(ws.gru_gi, L, 3 * C);
  nn::multiply_streamed(ws.gru_in, wih_t.topRows(2 * C), ws.gru_gi);
  ws.gru_gi.rowwise() += ws.gru_map.row(0);
  nn::ensure(ws.state, 1, C);
  ws.state.setZero();
  for (int l = 0; l < L; ++l) {
    w.gru.step(ws.gru_gi.row(l), ws.state, ws.gru_gh, ws.state_next);
    ws.state.swap(ws.state_next);
  }
  tr.gru_state = ws.state.row(0);
}

void GraphWorldHead::interaction_context(const InferenceSettings& s, Trace& tr) {
  const ModelWeights& w = *w_;
  const int K = s.K, C = w.config.arch.C, Me = w.config.arch.M_ego;
  const NeighbourSelection& sel = tr.selection;
  Workspace& ws = ws_;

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
}

void GraphWorldHead::current_world_state(const ModelInputs& in, const EncodedFrame& enc,
                                         const InferenceSettings& s, Trace& tr) {
  const ModelWeights& w = *w_;
  const int K = s.K, C = w.config.arch.C, N = in.agents();
  const NeighbourSelection& sel = tr.selection;
  Workspace& ws = ws_;

  // w_i = f_i + phi_a(c_int, MLP([f_i, p_i - p_ego])); w_ego = f_ego + phi_e(c_int).
  nn::ensure(ws.rel_in, K, C + 2);
  ws.rel_in.leftCols(C) = tr.f_nbr;
  for (int j = 0; j < K; ++j) {
    const int i = sel.index[at(j)];
    ws.rel_in(j, C) = i >= 0 ? in.x(i) * kInvPosScale : 0.0f;
    ws.rel_in(j, C + 1) = i >= 0 ? in.y(i) * kInvPosScale : 0.0f;
  }
  w.rel_mlp.forward(ws.rel_in, ws.rel_hidden, ws.rel);
  // phi_a's first layer on [c_int, r_j]: the c_int half is the same for every neighbour.
  w.phi_a.fc1.forward_with_shared(ws.rel, ws.c_int, true, ws.phi_a_shared, ws.phi_a_hidden);
  nn::relu_inplace(ws.phi_a_hidden);
  w.phi_a.fc2.forward(ws.phi_a_hidden, ws.phi_out);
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
}

void GraphWorldHead::target_world_state(const ModelInputs& in, const EncodedFrame& enc, Trace& tr) {
  const ModelWeights& w = *w_;
  const Architecture& a = w.config.arch;
  const int C = a.C, N = in.agents(), Me = a.M_ego;
  Workspace& ws = ws_;

  // W_tgt = phi_tgt([mean_m Q_motion, mean_m Q~_ego, M]) on the selected rows only; the
  // [mean_m Q~_ego, M] half is the same for every row.
  nn::ensure(ws.qe_bar, C);
  ws.qe_bar = tr.q_ego_tilde.colwise().sum() / static_cast<float>(Me);
  const nn::Vec& qe_bar = ws.qe_bar;
  const auto R = static_cast<Eigen::Index>(ws.active_rows.size());
  nn::ensure(ws.tgt_in, R, C);
  for (Eigen::Index k = 0; k < R; ++k) {
    const int r = ws.active_rows[static_cast<std::size_t>(k)];
    if (r < N) {
      ws.tgt_in.row(k) =
          enc.q_motion.middleRows(r * a.M, a.M).colwise().sum() / static_cast<float>(a.M);
    } else {
      ws.tgt_in.row(k) = qe_bar;
    }
  }
  nn::ensure(ws.tgt_shared_in, 1, 2 * C);
  ws.tgt_shared_in.leftCols(C) = qe_bar;
  ws.tgt_shared_in.rightCols(C) = enc.map_pooled;
  w.phi_tgt.fc1.forward_with_shared(ws.tgt_in, ws.tgt_shared_in, false, ws.tgt_shared,
                                    ws.tgt_hidden);
  nn::relu_inplace(ws.tgt_hidden);
  w.phi_tgt.fc2.forward(ws.tgt_hidden, ws.tgt_out);
  nn::ensure(tr.w_tgt, N + 1, C);
  tr.w_tgt.setZero();
  for (Eigen::Index k = 0; k < R; ++k)
    tr.w_tgt.row(ws.active_rows[static_cast<std::size_t>(k)]) = ws.tgt_out.row(k);
}

void GraphWorldHead::flow_condition(const EncodedFrame& enc, const InferenceSettings& s,
                                    Trace& tr) {
  const ModelWeights& w = *w_;
  const int K = s.K, C = w.config.arch.C;
  const NeighbourSelection& sel = tr.selection;
  Workspace& ws = ws_;
  const nn::Vec& qe_bar = ws.qe_bar;  // target_world_state's mean of Q~_ego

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
  nn::multiply_streamed(nn::ConstMatMap(ws.g.data(), 1, C), fc1.weight_t.bottomRows(C),
                        nn::MatMap(ws.v_shared.data(), 1, C));
  ws.v_shared += fc1.bias;
  const auto R = static_cast<Eigen::Index>(ws.active_rows.size());
  nn::ensure(ws.w_active, R, C);
  for (Eigen::Index k = 0; k < R; ++k)
    ws.w_active.row(k) = wstate.row(ws.active_rows[static_cast<std::size_t>(k)]);
  nn::ensure(ws.v_hidden, R, C);
  nn::multiply_streamed(ws.w_active, fc1.weight_t.topRows(C), ws.v_hidden);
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
  const int N = in.agents();
  const Eigen::Index agents_active = motion_queries(wstate, enc, N, out);
  importance(enc, N, agents_active, out);
  motion_head(in, N, out);
  ego_plans(wstate, in, tr, N, out);
}

// Returns how many selected agents (rows of ws_.phi_c_in) there are.
Eigen::Index GraphWorldHead::motion_queries(const nn::Mat& wstate, const EncodedFrame& enc, int N,
                                            Decoded& out) {
  const ModelWeights& w = *w_;
  Workspace& ws = ws_;
  const int M = w.config.arch.M, C = w.config.arch.C;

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
  nn::ensure(ws.fused, N * M, 2 * C);
  if (enc.q_motion_is_f_plus_mode) {
    first_layers_factored(enc, N, out.q_motion_prime);
  } else {
    first_layers_dense(enc, N, out.q_motion_prime);
  }
  return agents_active;
}

void GraphWorldHead::importance(const EncodedFrame& enc, int N, Eigen::Index agents_active,
                                Decoded& out) {
  const ModelWeights& w = *w_;
  Workspace& ws = ws_;
  const int M = w.config.arch.M, C = w.config.arch.C;

  // One product serves both consumers of Q'_motion: Z = Q' [W_imp,a; W_motion,1]ᵀ. f_imp's first
  // layer on [Q' + W_i, f_ego] is Z_imp + W_i W_imp,aᵀ (non-zero only for selected agents) plus
  // W_imp,b f_ego + b, computed once; the motion head's first layer on α ⊙ Q' is α ⊙ Z_motion + b.
  const nn::Linear& fc1 = w.f_imp.fc1;
  nn::ensure(ws.imp_shared, C);
  nn::multiply_streamed(nn::ConstMatMap(enc.f_ego.data(), 1, C), fc1.weight_t.bottomRows(C),
                        nn::MatMap(ws.imp_shared.data(), 1, C));
  ws.imp_shared += fc1.bias;
  const nn::Vec& shared = ws.imp_shared;
  nn::ensure(ws.corrections, agents_active, C);
  nn::multiply_streamed(ws.phi_c_in.topRows(agents_active), fc1.weight_t.topRows(C),
                        ws.corrections);
  for (Eigen::Index k = 0; k < agents_active; ++k) {
    const int n = ws.active_rows[static_cast<std::size_t>(k)];
    for (int m = 0; m < M; ++m) ws.fused.block(n * M + m, 0, 1, C) += ws.corrections.row(k);
  }
  const bool parallel = Eigen::nbThreads() > 1 && N * M >= 2048;
  auto imp_hidden = ws.fused.leftCols(C);
  nn::for_each_row(N * M, parallel,
                   [&](int r) { nn::add_relu(&imp_hidden(r, 0), shared.data(), C); });
  nn::ensure(ws.imp_out, N * M, 1);
  ws.imp_out.noalias() = imp_hidden * w.f_imp.fc2.weight.transpose();
  nn::ensure(out.alpha, N, M);
  const float b2 = w.f_imp.fc2.bias[0];
  nn::for_each_row(N * M, parallel,
                   [&](int r) { out.alpha.data()[r] = nn::sigmoid(ws.imp_out(r, 0) + b2); });
  if (!w.config.arch.wscp) out.alpha.setOnes();
}

void GraphWorldHead::motion_head(const ModelInputs& in, int N, Decoded& out) {
  const ModelWeights& w = *w_;
  Workspace& ws = ws_;
  const Architecture& a = w.config.arch;
  const int M = a.M, C = a.C, T = a.T;
  const bool parallel = Eigen::nbThreads() > 1 && N * M >= 2048;

  // Motion head on alpha ⊙ Q'_motion.
  auto motion_hidden = ws.fused.rightCols(C);
  const nn::Vec& motion_b1 = w.motion_head.fc1.bias;
  nn::for_each_row(N * M, parallel, [&](int r) {
    nn::scale_add_relu(&motion_hidden(r, 0), out.alpha.data()[r], motion_b1.data(), C);
  });
  nn::ensure(ws.motion_out, N * M, w.motion_head.fc2.out());
  nn::multiply_streamed(motion_hidden, w.motion_head.fc2.weight_t, ws.motion_out);
  ws.motion_out.rowwise() += w.motion_head.fc2.bias;
  nn::ensure(out.motion_logits, N, M);
  nn::ensure(out.motion_traj, N * M, 2 * T);
  const int vcol = (a.L - 1) * kStateDim + 4;  // current vx, vy in the history rows
  const bool prior = a.velocity_prior;
  nn::for_each_row(N * M, parallel, [&](int r) {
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
  });
  out.motion_prob = out.motion_logits;
  nn::softmax_rows(out.motion_prob);
}

void GraphWorldHead::ego_plans(const nn::Mat& wstate, const ModelInputs& in, const Trace& tr, int N,
                               Decoded& out) {
  const ModelWeights& w = *w_;
  Workspace& ws = ws_;
  const Architecture& a = w.config.arch;
  const int T = a.T;
  const bool prior = a.velocity_prior;

  // Ego plans from Q'_plan = Q~_ego + w_ego.
  out.q_plan = tr.q_ego_tilde.rowwise() + wstate.row(N);
  if (a.plan_attends_motion) plan_attends_motion(wstate, N, out);
  w.plan_head.forward(out.q_plan, ws.plan_hidden, ws.plan_out);
  if (a.plan_score_head) {
    w.plan_score.forward(out.q_plan, ws.plan_hidden, ws.plan_score_out);
    ws.plan_logits = ws.plan_score_out.col(0).transpose();
  } else {
    ws.plan_logits = ws.plan_out.col(0).transpose();
  }
  out.plan_logits = ws.plan_logits.row(0);
  nn::softmax_rows(ws.plan_logits);
  out.plan_prob = ws.plan_logits.row(0);
  out.plan_traj = kTrajScale * ws.plan_out.rightCols(2 * T);
  if (a.plan_anchors) out.plan_traj += w.plan_anchors;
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

// Q_plan <- LN(Q_plan + CrossAttn(Q_plan, [α ⊙ Q'_motion of the selected agents; w_ego])). Only
// the selected agents' modes are keys (the reference masks the others out); the weights are then
// spread to the reference's layout, one column per (agent, mode) and one for w_ego.
void GraphWorldHead::plan_attends_motion(const nn::Mat& wstate, int N, Decoded& out) {
  const ModelWeights& w = *w_;
  Workspace& ws = ws_;
  const Architecture& a = w.config.arch;
  const int M = a.M, C = a.C;
  int agents = 0;
  for (int r : ws.active_rows) agents += r < N ? 1 : 0;
  nn::ensure(ws.plan_keys, agents * M + 1, C);
  int k = 0;
  for (int r : ws.active_rows) {
    if (r >= N) continue;
    for (int m = 0; m < M; ++m)
      ws.plan_keys.row(k * M + m) = out.alpha(r, m) * out.q_motion_prime.row(r * M + m);
    ++k;
  }
  ws.plan_keys.row(agents * M) = wstate.row(N);
  ws.plan_key_valid.assign(at(agents * M + 1), 1);
  w.plan_motion_attn.forward(out.q_plan, ws.plan_keys, ws.plan_key_valid, ws.plan_attn,
                             ws.plan_attn_out, &ws.plan_attn_weights);
  out.q_plan += ws.plan_attn_out;
  w.plan_motion_norm.forward_inplace(out.q_plan);
  nn::ensure(out.plan_motion_attn, ws.plan_attn_weights.rows(), N * M + 1);
  out.plan_motion_attn.setZero();
  k = 0;
  for (int r : ws.active_rows) {
    if (r >= N) continue;
    out.plan_motion_attn.middleCols(r * M, M) = ws.plan_attn_weights.middleCols(k * M, M);
    ++k;
  }
  out.plan_motion_attn.col(N * M) = ws.plan_attn_weights.col(agents * M);
}

// Q'_motion = LN(Q_motion + phi_c(W_n)) for every (agent, mode) pair, then Z = Q' Sᵀ.
void GraphWorldHead::first_layers_dense(const EncodedFrame& enc, int N, nn::Mat& q_prime) {
  Workspace& ws = ws_;
  const int M = w_->config.arch.M, C = w_->config.arch.C;
  // Viewed as [N, M * C], mode m of every agent is the column block m * C.
  const nn::ConstMatMap qm(enc.q_motion.data(), N, M * C);
  nn::MatMap qp(q_prime.data(), N, M * C);
  nn::for_each_row(M, Eigen::nbThreads() > 1 && N * M >= 2048, [&](int m) {
    qp.middleCols(m * C, C) = qm.middleCols(m * C, C) + ws.phi_c_rows;
  });
  w_->motion_norm.forward_inplace(q_prime);
  nn::multiply_streamed(q_prime, stacked_first_layers_t_, ws.fused);
}

// Q_motion + phi_c(W_n) = a_n + e_m (agent part, mode query). With both centred,
// LN(a_n + e_m) = γ ⊙ (ã_n + ẽ_m) s_nm + β where s_nm = 1 / sqrt(|ã_n + ẽ_m|² / C + eps) and
// |ã_n + ẽ_m|² = |ã_n|² + |ẽ_m|² + 2 ã_n·ẽ_m. So Z = Q' Sᵀ = s_nm (ã_n Gᵀ + ẽ_m Gᵀ) + S β with
// G = S diag(γ): one product per agent and one per mode (at load) instead of one per pair.
void GraphWorldHead::first_layers_factored(const EncodedFrame& enc, int N, nn::Mat& q_prime) {
  Workspace& ws = ws_;
  const int M = w_->config.arch.M, C = w_->config.arch.C;
  const nn::LayerNorm& norm = w_->motion_norm;
  nn::ensure(ws.agents_centred, N, C);
  nn::ensure(ws.agents_sq, N);
  ws.agents_centred = enc.f + ws.phi_c_rows;
  for (int n = 0; n < N; ++n) {
    auto row = ws.agents_centred.row(n);
    row.array() -= row.mean();
    ws.agents_sq[n] = row.squaredNorm();
  }
  nn::ensure(ws.pair_dots, N, M);
  nn::multiply_streamed(ws.agents_centred, modes_centred_t_, ws.pair_dots);
  nn::ensure(ws.agents_projected, N, 2 * C);
  nn::multiply_streamed(ws.agents_centred, stacked_gamma_t_, ws.agents_projected);
  const float inv_c = 1.0f / static_cast<float>(C);
  nn::for_each_row(N * M, Eigen::nbThreads() > 1 && N * M >= 2048, [&](int r) {
    const int n = r / M, m = r % M;
    const float sq = ws.agents_sq[n] + modes_sq_[m] + 2.0f * ws.pair_dots(n, m);
    const float inv = 1.0f / std::sqrt(sq * inv_c + norm.eps);
    nn::scaled_sum_plus(&ws.fused(r, 0), &ws.agents_projected(n, 0), &modes_projected_(m, 0), inv,
                        stacked_beta_.data(), 2 * C);
    nn::scaled_sum_affine(&q_prime(r, 0), &ws.agents_centred(n, 0), &modes_centred_(m, 0), inv,
                          norm.weight.data(), norm.bias.data(), C);
  });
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
