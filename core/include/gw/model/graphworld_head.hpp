#pragma once

#include <memory>

#include "gw/model/encoded_frame.hpp"
#include "gw/model/model_inputs.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/model/trace.hpp"

namespace gw::model {

// ECIG + WSCP + heads. One instance keeps its scratch buffers, so repeated replans of frames of
// the same size reuse memory. Not thread-safe: one head per thread.
class GraphWorldHead {
 public:
  explicit GraphWorldHead(std::shared_ptr<const ModelWeights> weights);

  const ModelWeights& weights() const { return *w_; }
  void replan(const ModelInputs& in, const EncodedFrame& enc, const InferenceSettings& s,
              Trace& trace);
  // W(t) piecewise linear through the solver states, and the plan decoded from it.
  void probe(const Trace& trace, const ModelInputs& in, const EncodedFrame& enc, float t,
             nn::Mat& w_t, Decoded& out);

 private:
  void ecig(const EncodedFrame& enc, const InferenceSettings& s, Trace& tr);
  void world_state(const ModelInputs& in, const EncodedFrame& enc, const InferenceSettings& s,
                   Trace& tr);
  // world_state's stages, in order.
  void gru_world_encoder(const ModelInputs& in, const EncodedFrame& enc, const InferenceSettings& s,
                         Trace& tr);
  void interaction_context(const InferenceSettings& s, Trace& tr);
  void current_world_state(const ModelInputs& in, const EncodedFrame& enc,
                           const InferenceSettings& s, Trace& tr);
  void target_world_state(const ModelInputs& in, const EncodedFrame& enc, Trace& tr);
  void flow_condition(const EncodedFrame& enc, const InferenceSettings& s, Trace& tr);
  void flow(const InferenceSettings& s, Trace& tr);
  void velocity_field(const nn::Mat& w, float t, const Trace& tr, nn::Mat& v);
  void decode(const nn::Mat& w, const ModelInputs& in, const EncodedFrame& enc, const Trace& tr,
              Decoded& out);
  // decode's stages, in order.
  Eigen::Index motion_queries(const nn::Mat& w, const EncodedFrame& enc, int N, Decoded& out);
  void importance(const EncodedFrame& enc, int N, Eigen::Index agents_active, Decoded& out);
  void motion_head(const ModelInputs& in, int N, Decoded& out);
  void ego_plans(const nn::Mat& w, const ModelInputs& in, const Trace& tr, int N, Decoded& out);
  void plan_attends_motion(const nn::Mat& w, int N, Decoded& out);
  // Q'_motion and the stacked first-layer product Z = Q' Sᵀ (into the workspace's fused).
  void first_layers_dense(const EncodedFrame& enc, int N, nn::Mat& q_prime);
  void first_layers_factored(const EncodedFrame& enc, int N, nn::Mat& q_prime);

  // The settings the head runs with: s itself, or for a model without ECIG every agent as a key.
  const InferenceSettings& effective(const ModelInputs& in, const InferenceSettings& s);

  std::shared_ptr<const ModelWeights> w_;
  InferenceSettings all_agents_;
  // S = [f_imp.fc1 (its Q' half); heads.motion.fc1] [2C, C], transposed for multiply_streamed. For
  // encoder-made motion queries also (S diag γ)ᵀ and S β of the motion LayerNorm, the centred mode
  // queries (and transposed), their squared norms and their projection through S diag γ.
  nn::Mat stacked_first_layers_t_, stacked_gamma_t_, modes_centred_, modes_centred_t_,
      modes_projected_;
  nn::Vec stacked_beta_, modes_sq_;
  // Buffers kept between replans; each has one use so that shapes stay fixed.
  struct Workspace {
    nn::MultiheadAttention::Scratch self_attn, cross_attn, int_attn, plan_attn;
    nn::Mat plan_keys, plan_attn_out, plan_attn_weights, plan_score_out;
    std::vector<char> plan_key_valid;
    nn::Mat self_out, cross_out, int_out;
    nn::Mat rel_hidden, phi_a_hidden, phi_e_hidden, tgt_hidden;
    nn::Mat state, state_next, gru_in, gru_gi, gru_gh, ego_scaled, ego_h, nbr_rows, nbr_scaled,
        nbr_h;
    nn::Mat kv, c_int, rel_in, rel, phi_out, phi_e_out, tgt_in, tgt_out, cond_in, cond_out;
    nn::Mat gru_map, phi_a_shared, tgt_shared_in, tgt_shared;
    nn::Vec qe_bar, g, v_shared, imp_shared;
    nn::Mat corrections;
    nn::Mat time_in, time_out, w_active, v_hidden, v_out, v2, predicted;
    nn::Mat agents_centred, pair_dots, agents_projected;
    nn::Vec agents_sq;
    nn::Mat phi_c_in, phi_c_out, phi_c_rows, fused, imp_out, motion_out, plan_hidden, plan_out,
        plan_logits;
    std::vector<char> key_valid;
    std::vector<int> active_rows;
  } ws_;
};

}  // namespace gw::model
