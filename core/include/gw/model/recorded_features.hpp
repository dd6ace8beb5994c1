#pragma once

#include "gw/model/encoded_frame.hpp"
#include "gw/model/model_config.hpp"
#include "gw/scene.hpp"

namespace gw::model {

// True when frame `k` carries a user's model features (instance_features present).
bool has_recorded_features(const Scene& scene, std::size_t k);

// The head's inputs from the recorded tensors of frame k: instance_features, ego_feature,
// motion_queries and planning_queries are required together; map_embedding is optional (its
// mean over elements is M; without it M is zero). Throws LoadError naming the tensor when a
// tensor is missing or its C, M or M_ego differs from the model's.
void encoded_from_recorded(const Scene& scene, std::size_t k, const Architecture& arch,
                           EncodedFrame& out);

}  // namespace gw::model
