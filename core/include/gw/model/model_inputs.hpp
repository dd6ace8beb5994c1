#pragma once

#include <cstdint>
#include <vector>

#include "gw/model/model_config.hpp"
#include "gw/nn/tensor.hpp"
#include "gw/scene.hpp"

namespace gw::model {

// The network's inputs for one frame, in the current ego frame. Mirrors
// python/graphworld/features.py exactly (computed in double, stored as float).
struct ModelInputs {
  std::vector<std::int64_t> agent_ids;  // track id of row i
  nn::Mat agent_hist;                   // [N, L * 7]: history step l at columns 7l..7l+6
  std::vector<int> agent_class;         // [N]
  std::vector<float> agent_score;       // [N] detection score, 1 without one; selection only
  nn::Mat agent_size;                   // [N, 2]: length, width
  nn::Mat ego_hist;                     // [L, 7]
  int command = 1;                      // 0 left, 1 straight, 2 right
  nn::Mat map_pts;                      // [P, map_points * 2]
  std::vector<int> map_type;            // [P]
  std::vector<std::int64_t> map_ids;    // [P] scene map element id of row p
  std::vector<int> map_signal;          // [P] 0: no signal, else 1 + SignalState

  int agents() const { return static_cast<int>(agent_ids.size()); }
  int map_elements() const { return static_cast<int>(map_type.size()); }
  float x(int i) const { return agent_hist(i, agent_hist.cols() - kStateDim); }
  float y(int i) const { return agent_hist(i, agent_hist.cols() - kStateDim + 1); }
};

inline constexpr double kMapRange = 60.0;   // metres
inline constexpr int kMaxMapElements = 64;  // nearest first

ModelInputs build_model_inputs(const Scene& scene, std::size_t frame, const Architecture& arch);

}  // namespace gw::model
