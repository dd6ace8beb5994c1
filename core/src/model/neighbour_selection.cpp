#include "gw/model/neighbour_selection.hpp"

#include <algorithm>
#include <cmath>

namespace gw::model {

int NeighbourSelection::selected() const {
  return static_cast<int>(std::count_if(index.begin(), index.end(), [](int i) { return i >= 0; }));
}

void select_neighbours(const ModelInputs& in, const InferenceSettings& s, NeighbourSelection& out) {
  const int N = in.agents(), K = s.K;
  out.distance.resize(static_cast<std::size_t>(N));
  out.candidates.clear();
  int nearest_usable = -1;
  for (int i = 0; i < N; ++i) {
    const float x = in.x(i), y = in.y(i);
    const float d = std::sqrt(x * x + y * y);
    out.distance[static_cast<std::size_t>(i)] = d;
    const auto row = static_cast<std::size_t>(i);
    const auto cls = row < in.agent_class.size() ? static_cast<AgentClass>(in.agent_class[row])
                                                 : AgentClass::Other;
    const float score = row < in.agent_score.size() ? in.agent_score[row] : 1.0f;
    if (left_out(in.agent_ids[row], cls, score, s).by != LeftOutBy::Nothing) continue;
    if (nearest_usable < 0 || d < out.distance[static_cast<std::size_t>(nearest_usable)])
      nearest_usable = i;
    if (s.strategy == NeighbourStrategy::Nearest || d < s.tau) out.candidates.push_back(i);
  }
  // Nearest first, ties by row (std::sort: stable_sort would allocate on every replan).
  std::sort(out.candidates.begin(), out.candidates.end(), [&](int a, int b) {
    const float da = out.distance[static_cast<std::size_t>(a)],
                db = out.distance[static_cast<std::size_t>(b)];
    return da < db || (da == db && a < b);
  });
  out.index.assign(static_cast<std::size_t>(K), -1);
  out.mask.assign(static_cast<std::size_t>(K), 0);
  out.slot_distance.assign(static_cast<std::size_t>(K), 0.0f);
  if (!out.candidates.empty()) {
    out.fallback = NeighbourSelection::Fallback::None;
    const int k = std::min(K, static_cast<int>(out.candidates.size()));
    for (int j = 0; j < k; ++j) {
      out.index[static_cast<std::size_t>(j)] = out.candidates[static_cast<std::size_t>(j)];
      out.mask[static_cast<std::size_t>(j)] = 1;
    }
  } else if (nearest_usable >= 0) {
    out.fallback = NeighbourSelection::Fallback::NearestOutsideRadius;
    out.index[0] = nearest_usable;
    out.mask[0] = 1;
  } else {
    out.fallback = NeighbourSelection::Fallback::EgoSelf;
    out.mask[0] = 1;
  }
  for (int j = 0; j < K; ++j) {
    const int i = out.index[static_cast<std::size_t>(j)];
    if (i >= 0)
      out.slot_distance[static_cast<std::size_t>(j)] = out.distance[static_cast<std::size_t>(i)];
  }
}

}  // namespace gw::model
