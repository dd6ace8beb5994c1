#include "gw/eval/result_ranking.hpp"

#include <algorithm>
#include <cmath>

namespace gw::eval {

std::vector<std::string> result_methods(const std::vector<FrameResult>& results) {
  std::vector<std::string> methods;
  for (const FrameResult& r : results) {
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
  }
  return methods;
}

std::vector<RankedResult> rank_results(const std::vector<FrameResult>& results,
                                       const std::string& method, ResultCriterion c,
                                       int horizon_s) {
  const auto h = static_cast<std::size_t>(std::clamp(horizon_s, 1, 6) - 1);
  std::vector<RankedResult> ranked;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const FrameResult& r = results[i];
    if (r.method != method || !r.scores) continue;
    const double score = c == ResultCriterion::Collision ? r.scores->collision[h] : r.scores->l2[h];
    if (!std::isfinite(score) || (c == ResultCriterion::Collision && score <= 0)) continue;
    ranked.push_back({i, score});
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const RankedResult& a, const RankedResult& b) { return a.score > b.score; });
  return ranked;
}

}  // namespace gw::eval
