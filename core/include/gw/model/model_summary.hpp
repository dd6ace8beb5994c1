#pragma once

#include <string>

#include "gw/model/model_weights.hpp"

namespace gw::model {

// One line on what the weights are and how far to trust them: the "summary" its training wrote
// into the metadata (python/graphworld/train.py), else what the metadata says of its training.
std::string model_summary(const ModelWeights& w);

}  // namespace gw::model
