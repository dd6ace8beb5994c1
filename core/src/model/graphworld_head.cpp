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

// Rows [row0, row0 + n) of a matrix as a mean row vector.
nn::Vec mean_rows(const nn::Mat& m, Eigen::Index row0, Eigen::Index n) {
  return m.middleRows(row0, n).colwise().sum() / static_cast<float>(n);
}

}  // namespace

nn::Mat Trace::ecig_attn_mean(int heads) const {
  const Eigen::Index q = ecig_attn.rows() / heads;
  nn::Mat mean = nn::Mat::Zero(q, ecig_attn.cols());
  for (int h = 0; h < heads; ++h) mean += ecig_attn.middleRows(h * q, q);
  return mean / static_cast<float>(heads);
}

GraphWorldHead::GraphWorldHead(std::shared_ptr<const ModelWeights> weights)
    : w_(std::move(weights)) {}

void GraphWorldHead::replan(const ModelInputs& in, const EncodedFrame& enc,
                            const InferenceSettings& s, Trace& tr) {
  auto t0 = Clock::now();
  select_neighbours(in, s, tr.selection);
  tr.times.selection_ms = ms_since(t0);
  ecig(in, enc, s, tr);
  tr.times.ecig_ms = ms_since(t0);
  world_state(in, enc, s, tr);
  tr.times.world_ms = ms_since(t0);
  flow(enc, s, tr);
  tr.times.flow_ms = ms_since(t0);
  decode(tr.w_steps.back(), in, enc, tr, tr.decoded);
  tr.times.decode_ms = ms_since(t0);
}

void GraphWorldHead::ecig(const ModelInputs&, const EncodedFrame& enc, const InferenceSettings& s,
                          Trace& tr) {
  const ModelWeights& w = *w_;
  const int K = s.K, C = w.config.arch.C;
  const NeighbourSelection& sel = tr.selection;
  nn::ensure(tr.f_nbr, K, C);
  for (int j = 0; j < K; ++j) {
    const int i = sel.index[static_cast<std::size_t>(j)];
    if (i >= 0) {
      tr.f_nbr.row(j) = enc.f.row(i);
    } else if (sel.mask[static_cast<std::size_t>(j)]) {
      tr.f_nbr.row(j) = enc.f_ego;  // no agent at all: the ego attends to itself
    } else {
      tr.f_nbr.row(j).setZero();
    }
  }
  if (s.graph == GraphStructure::Full) {
    w.nbr_self_attn.forward(tr.f_nbr, tr.f_nbr, sel.mask, s_.attn, s_.a, nullptr);
    tr.f_nbr += s_.a;
    w.nbr_self_norm.forward_inplace(tr.f_nbr);
  }
  w.cross_attn.forward(enc.q_ego, tr.f_nbr, sel.mask, s_.attn, s_.a, &tr.ecig_attn);
  tr.q_ego_tilde = enc.q_ego + s_.a;
  w.cross_norm.forward_inplace(tr.q_ego_tilde);
}

void GraphWorldHead::world_state(const ModelInputs& in, const EncodedFrame& enc,
                                 const InferenceSettings& s, Trace& tr) {
  const ModelWeights& w = *w_;
  const Architecture& a = w.config.arch;
  const int K = s.K, C = a.C, L = a.L, N = in.agents(), Me = a.M_ego;
  const NeighbourSelection& sel = tr.selection;

  // GRU world encoder over the L-frame history of the ego and its neighbours, with the map.
  nn::Mat state = nn::Mat::Zero(1, C), next;
  nn::ensure(s_.rows, K, kStateDim);
  nn::Mat x(1, 3 * C), scaled;
  for (int l = 0; l < L; ++l) {
    scale_states(in.ego_hist.row(l), scaled);
    w.hist_ego.forward(scaled, s_.b);
    nn::relu_inplace(s_.b);
    for (int j = 0; j < K; ++j) {
      const int i = sel.index[static_cast<std::size_t>(j)];
      if (i >= 0) {
        s_.rows.row(j) = in.agent_hist.block(i, l * kStateDim, 1, kStateDim);
      } else {
        s_.rows.row(j).setZero();
      }
    }
    scale_states(s_.rows, scaled);
    w.hist_nbr.forward(scaled, s_.c);
    nn::relu_inplace(s_.c);
    nn::Vec sum = nn::Vec::Zero(C);
    float count = 0;
    for (int j = 0; j < K; ++j) {
      if (sel.mask[static_cast<std::size_t>(j)] && sel.index[static_cast<std::size_t>(j)] >= 0 &&
          s_.rows(j, 6) > 0.5f) {
        sum += s_.c.row(j);
        count += 1;
      }
    }
    x.block(0, 0, 1, C) = s_.b;
    x.block(0, C, 1, C) = sum / std::max(count, 1.0f);
    x.block(0, 2 * C, 1, C) = enc.map_pooled;
    w.gru.forward(x, state, s_.a, s_.d, next);
    state = next;
  }
  tr.gru_state = state.row(0);

  // c_int = LN(s_t + CrossAttn(s_t, Q~_ego ∪ F_nbr)).
  nn::ensure(s_.kv, Me + K, C);
  s_.kv.topRows(Me) = tr.q_ego_tilde;
  s_.kv.bottomRows(K) = tr.f_nbr;
  s_.key_valid.assign(static_cast<std::size_t>(Me), 1);
  s_.key_valid.insert(s_.key_valid.end(), sel.mask.begin(), sel.mask.end());
  w.int_attn.forward(state, s_.kv, s_.key_valid, s_.attn, s_.a, &tr.int_attn);
  nn::Mat c_int = state + s_.a;
  w.int_norm.forward_inplace(c_int);
  tr.c_int = c_int.row(0);

  // w_i = f_i + phi_a(c_int, MLP([f_i, p_i - p_ego])); w_ego = f_ego + phi_e(c_int).
  nn::Mat rel_in(K, C + 2);
  rel_in.leftCols(C) = tr.f_nbr;
  for (int j = 0; j < K; ++j) {
    const int i = sel.index[static_cast<std::size_t>(j)];
    rel_in(j, C) = i >= 0 ? in.x(i) * kInvPosScale : 0.0f;
    rel_in(j, C + 1) = i >= 0 ? in.y(i) * kInvPosScale : 0.0f;
  }
  nn::Mat rel, phi_in(K, 2 * C), phi_out;
  w.rel_mlp.forward(rel_in, s_.hidden, rel);
  phi_in.leftCols(C) = c_int.replicate(K, 1);
  phi_in.rightCols(C) = rel;
  w.phi_a.forward(phi_in, s_.hidden, phi_out);
  tr.w_cur = nn::Mat::Zero(N + 1, C);
  tr.row_mask.assign(static_cast<std::size_t>(N + 1), 0);
  for (int j = 0; j < K; ++j) {
    const int i = sel.index[static_cast<std::size_t>(j)];
    if (i < 0 || !sel.mask[static_cast<std::size_t>(j)]) continue;
    tr.w_cur.row(i) = tr.f_nbr.row(j) + phi_out.row(j);
    tr.row_mask[static_cast<std::size_t>(i)] = 1;
  }
  w.phi_e.forward(c_int, s_.hidden, phi_out);
  tr.w_cur.row(N) = enc.f_ego + phi_out.row(0);
  tr.row_mask[static_cast<std::size_t>(N)] = 1;

  // W_tgt = phi_tgt([mean_m Q_motion, mean_m Q~_ego, M]) on the selected rows only.
  const nn::Vec qe_bar = mean_rows(tr.q_ego_tilde, 0, Me);
  s_.active_rows.clear();
  for (int r = 0; r <= N; ++r) {
    if (tr.row_mask[static_cast<std::size_t>(r)]) s_.active_rows.push_back(r);
  }
  const auto R = static_cast<Eigen::Index>(s_.active_rows.size());
  nn::Mat tgt_in(R, 3 * C), tgt_out;
  for (Eigen::Index k = 0; k < R; ++k) {
    const int r = s_.active_rows[static_cast<std::size_t>(k)];
    tgt_in.block(k, 0, 1, C) = r < N ? mean_rows(enc.q_motion, r * a.M, a.M) : qe_bar;
    tgt_in.block(k, C, 1, C) = qe_bar;
    tgt_in.block(k, 2 * C, 1, C) = enc.map_pooled;
  }
  w.phi_tgt.forward(tgt_in, s_.hidden, tgt_out);
  tr.w_tgt = nn::Mat::Zero(N + 1, C);
  for (Eigen::Index k = 0; k < R; ++k)
    tr.w_tgt.row(s_.active_rows[static_cast<std::size_t>(k)]) = tgt_out.row(k);

  // Flow condition from mean Q~_ego, mean F_nbr (over the keys) and M.
  nn::Vec fn_sum = nn::Vec::Zero(C);
  float keys = 0;
  for (int j = 0; j < K; ++j) {
    if (sel.mask[static_cast<std::size_t>(j)]) {
      fn_sum += tr.f_nbr.row(j);
      keys += 1;
    }
  }
  nn::Mat cond_in(1, 3 * C), cond_out;
  cond_in.block(0, 0, 1, C) = qe_bar;
  cond_in.block(0, C, 1, C) = fn_sum / std::max(keys, 1.0f);
  cond_in.block(0, 2 * C, 1, C) = enc.map_pooled;
  w.cond_proj.forward(cond_in, cond_out);
  tr.flow_cond = cond_out.row(0);
}

void GraphWorldHead::velocity_field(const nn::Mat& wstate, float t, const Trace& tr, nn::Mat& v) {
  const ModelWeights& w = *w_;
  const int C = w.config.arch.C, half = C / 2;
  nn::Mat emb(1, C), temb;
  for (int j = 0; j < half; ++j) {
    const float ang = t * w.time_freqs[j];
    emb(0, j) = std::sin(ang);
    emb(0, half + j) = std::cos(ang);
  }
  w.time_proj.forward(emb, temb);
  const nn::Vec g = temb.row(0) + tr.flow_cond;
  // fc1([w_r, g]) = W_a w_r + (W_b g + b): the second term is the same for every row.
  const nn::Linear& fc1 = w.velocity.fc1;
  const nn::Vec shared = g * fc1.weight.rightCols(C).transpose() + fc1.bias;
  const auto R = static_cast<Eigen::Index>(s_.active_rows.size());
  nn::ensure(s_.a, R, C);
  for (Eigen::Index k = 0; k < R; ++k)
    s_.a.row(k) = wstate.row(s_.active_rows[static_cast<std::size_t>(k)]);
  nn::ensure(s_.hidden, R, C);
  s_.hidden.noalias() = s_.a * fc1.weight.leftCols(C).transpose();
  s_.hidden.rowwise() += shared;
  nn::relu_inplace(s_.hidden);
  w.velocity.fc2.forward(s_.hidden, s_.b);
  nn::ensure(v, wstate.rows(), C);
  v.setZero();
  for (Eigen::Index k = 0; k < R; ++k)
    v.row(s_.active_rows[static_cast<std::size_t>(k)]) = s_.b.row(k);
}

void GraphWorldHead::flow(const EncodedFrame&, const InferenceSettings& s, Trace& tr) {
  const int S = s.S;
  const double dt = 1.0 / S;
  const auto dtf = static_cast<float>(dt);
  tr.w_steps.resize(static_cast<std::size_t>(S + 1));
  tr.v_steps.resize(static_cast<std::size_t>(S));
  tr.w_steps[0] = tr.w_cur;
  nn::Mat v2, predicted;
  for (int k = 0; k < S; ++k) {
    const double t = k * dt;
    const nn::Mat& wk = tr.w_steps[static_cast<std::size_t>(k)];
    nn::Mat& v = tr.v_steps[static_cast<std::size_t>(k)];
    velocity_field(wk, static_cast<float>(t), tr, v);
    if (s.solver == Solver::Heun) {
      predicted = wk + dtf * v;
      velocity_field(predicted, static_cast<float>(t + dt), tr, v2);
      v = 0.5f * (v + v2);
    }
    tr.w_steps[static_cast<std::size_t>(k + 1)] = wk + dtf * v;
  }
}

void GraphWorldHead::decode(const nn::Mat& wstate, const ModelInputs& in, const EncodedFrame& enc,
                            const Trace& tr, Decoded& out) {
  const ModelWeights& w = *w_;
  const Architecture& a = w.config.arch;
  const int N = in.agents(), M = a.M, C = a.C, T = a.T;

  // Q'_motion = LN(Q_motion + phi_c(W_i)); phi_c(0) is its bias for every unselected agent.
  nn::ensure(s_.c, N, C);
  for (int n = 0; n < N; ++n) s_.c.row(n) = w.phi_c.bias;
  for (int r : s_.active_rows) {
    if (r < N) s_.c.row(r) = wstate.row(r) * w.phi_c.weight.transpose() + w.phi_c.bias;
  }
  nn::ensure(out.q_motion_prime, N * M, C);
  for (int n = 0; n < N; ++n) {
    for (int m = 0; m < M; ++m)
      out.q_motion_prime.row(n * M + m) = enc.q_motion.row(n * M + m) + s_.c.row(n);
  }
  w.motion_norm.forward_inplace(out.q_motion_prime);

  // alpha = sigmoid(f_imp([Q'_motion + W_i, f_ego])); the f_ego half of fc1 is computed once.
  const nn::Linear& fc1 = w.f_imp.fc1;
  const nn::Vec shared = enc.f_ego * fc1.weight.rightCols(C).transpose() + fc1.bias;
  nn::ensure(s_.a, N * M, C);
  for (int n = 0; n < N; ++n) {
    for (int m = 0; m < M; ++m)
      s_.a.row(n * M + m) = out.q_motion_prime.row(n * M + m) + wstate.row(n);
  }
  nn::ensure(s_.hidden, N * M, C);
  s_.hidden.noalias() = s_.a * fc1.weight.leftCols(C).transpose();
  s_.hidden.rowwise() += shared;
  nn::relu_inplace(s_.hidden);
  w.f_imp.fc2.forward(s_.hidden, s_.b);
  nn::ensure(out.alpha, N, M);
  for (int n = 0; n < N; ++n) {
    for (int m = 0; m < M; ++m) out.alpha(n, m) = nn::sigmoid(s_.b(n * M + m, 0));
  }

  // Motion head on alpha ⊙ Q'_motion.
  for (int r = 0; r < N * M; ++r) s_.a.row(r) = out.alpha(r / M, r % M) * out.q_motion_prime.row(r);
  w.motion_head.forward(s_.a, s_.hidden, s_.d);
  nn::ensure(out.motion_logits, N, M);
  nn::ensure(out.motion_traj, N * M, 2 * T);
  for (int n = 0; n < N; ++n) {
    for (int m = 0; m < M; ++m) {
      const int r = n * M + m;
      out.motion_logits(n, m) = s_.d(r, 0);
      for (int k = 0; k < T; ++k) {
        out.motion_traj(r, 2 * k) = kTrajScale * s_.d(r, 1 + 2 * k) + in.x(n);
        out.motion_traj(r, 2 * k + 1) = kTrajScale * s_.d(r, 2 + 2 * k) + in.y(n);
      }
    }
  }
  out.motion_prob = out.motion_logits;
  nn::softmax_rows(out.motion_prob);

  // Ego plans from Q'_plan = Q~_ego + w_ego.
  out.q_plan = tr.q_ego_tilde.rowwise() + wstate.row(N);
  w.plan_head.forward(out.q_plan, s_.hidden, s_.d);
  nn::Mat logits = s_.d.col(0).transpose();
  out.plan_logits = logits.row(0);
  nn::softmax_rows(logits);
  out.plan_prob = logits.row(0);
  out.plan_traj = kTrajScale * s_.d.rightCols(2 * T);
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
  w_t = (1 - u) * tr.w_steps[static_cast<std::size_t>(k)] +
        u * tr.w_steps[static_cast<std::size_t>(k + 1)];
  s_.active_rows.clear();
  for (std::size_t r = 0; r < tr.row_mask.size(); ++r) {
    if (tr.row_mask[r]) s_.active_rows.push_back(static_cast<int>(r));
  }
  decode(w_t, in, enc, tr, out);
}

}  // namespace gw::model
