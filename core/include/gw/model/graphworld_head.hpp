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
  void ecig(const ModelInputs& in, const EncodedFrame& enc, const InferenceSettings& s, Trace& tr);
  void world_state(const ModelInputs& in, const EncodedFrame& enc, const InferenceSettings& s,
                   Trace& tr);
  void flow(const EncodedFrame& enc, const InferenceSettings& s, Trace& tr);
  void velocity_field(const nn::Mat& w, float t, const Trace& tr, nn::Mat& v);
  void decode(const nn::Mat& w, const ModelInputs& in, const EncodedFrame& enc, const Trace& tr,
              Decoded& out);

  std::shared_ptr<const ModelWeights> w_;
  struct Scratch {
    nn::Mat a, b, c, d, hidden, kv, rows;
    nn::Vec shared;
    nn::MultiheadAttention::Scratch attn;
    std::vector<char> key_valid;
    std::vector<int> active_rows;
  } s_;
};

}  // namespace gw::model
