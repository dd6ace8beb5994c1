#pragma once

#include <memory>

#include "gw/model/encoded_frame.hpp"
#include "gw/model/model_inputs.hpp"
#include "gw/model/model_weights.hpp"

namespace gw::model {

// State encoders used when a scene carries no recorded tensors: agent and ego history MLPs,
// learned mode and planning-query embeddings, command embedding, polyline map encoder.
class Encoders {
 public:
  explicit Encoders(std::shared_ptr<const ModelWeights> weights) : w_(std::move(weights)) {}
  void run(const ModelInputs& in, EncodedFrame& out);

 private:
  std::shared_ptr<const ModelWeights> w_;
  nn::Mat input_, hidden_, points_, point_features_, ego_in_, ego_out_;
};

// Scales a [rows, L * 7] block of states to network units (positions / 20, velocities / 10).
void scale_states(const nn::MatRef& states, nn::Mat& out);

}  // namespace gw::model
