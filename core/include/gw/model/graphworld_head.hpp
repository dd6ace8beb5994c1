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
  void flow(const InferenceSettings& s, Trace& tr);
  void velocity_field(const nn::Mat& w, float t, const Trace& tr, nn::Mat& v);
  void decode(const nn::Mat& w, const ModelInputs& in, const EncodedFrame& enc, const Trace& tr,
              Decoded& out);

  // The settings the head runs with: s itself, or for a model without ECIG every agent as a key.
  const InferenceSettings& effective(const ModelInputs& in, const InferenceSettings& s);

  std::shared_ptr<const ModelWeights> w_;
  InferenceSettings all_agents_;
  nn::Mat stacked_first_layers_;  // [2C, C]: f_imp.fc1 (its Q' half) over heads.motion.fc1
  // Buffers kept between replans; each has one use so that shapes stay fixed.
  struct Workspace {
    nn::MultiheadAttention::Scratch self_attn, cross_attn, int_attn;
    nn::Mat self_out, cross_out, int_out;
    nn::Mat rel_hidden, phi_a_hidden, phi_e_hidden, tgt_hidden;
    nn::Mat state, state_next, gru_in, gru_gi, gru_gh, ego_scaled, ego_h, nbr_rows, nbr_scaled,
        nbr_h;
    nn::Mat kv, c_int, rel_in, rel, phi_in, phi_out, phi_e_out, tgt_in, tgt_out, cond_in, cond_out;
    nn::Vec qe_bar, g, v_shared, imp_shared, correction;
    nn::Mat time_in, time_out, w_active, v_hidden, v_out, v2, predicted;
    nn::Mat phi_c_in, phi_c_out, phi_c_rows, fused, imp_out, motion_out, plan_hidden, plan_out,
        plan_logits;
    std::vector<char> key_valid;
    std::vector<int> active_rows;
  } ws_;
};

}  // namespace gw::model
