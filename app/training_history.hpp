#pragma once

#include <map>
#include <string>

namespace gw::app {

// The training history a weight file carries (metadata "history", written by
// python/graphworld/train.py: one object per epoch of each stage with its losses and validation
// numbers) as a table, one line per epoch; "" when the file has none. A history that does not
// read is said in one line, never an error: the weights themselves are fine.
std::string training_history_table(const std::map<std::string, std::string>& metadata);

}  // namespace gw::app
