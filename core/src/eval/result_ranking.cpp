#include "gw/eval/result_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "gw/score/driving_score.hpp"

namespace gw::eval {

std::vector<std::string> result_methods(const std::vector<FrameResult>& results) {
  std::vector<std::string> methods;
  for (const FrameResult& r : results) {
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
  }
  return methods;
}

std::string_view criterion_name(int c) {
  static constexpr std::string_view names[] = {"collision", "l2", "pdms", "epdms"};
  if (c >= 0 && c < 4) return names[c];
  if (c >= 4 && c < kResultCriteria) return score::column_name(static_cast<score::SubScore>(c - 4));
  return "?";
}

bool is_driving_criterion(int c) {
  return c >= static_cast<int>(ResultCriterion::Pdms) && c < kResultCriteria;
}

std::vector<RankedResult> rank_results(const std::vector<FrameResult>& results,
                                       const std::string& method, int criterion, int horizon_s) {
  const auto h = static_cast<std::size_t>(std::clamp(horizon_s, 1, 6) - 1);
  const bool driving = is_driving_criterion(criterion);
  std::vector<RankedResult> ranked;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const FrameResult& r = results[i];
    if (r.method != method) continue;
    if (driving) {
      if (!r.driving) continue;
      const std::optional<double> v = criterion == static_cast<int>(ResultCriterion::Pdms)
                                          ? r.driving->pdms
                                      : criterion == static_cast<int>(ResultCriterion::Epdms)
                                          ? r.driving->epdms
                                          : r.driving->sub[static_cast<std::size_t>(criterion - 4)];
      if (v && std::isfinite(*v) && *v < 1.0) ranked.push_back({i, *v});
      continue;
    }
    if (!r.scores) continue;
    const bool collision = criterion == static_cast<int>(ResultCriterion::Collision);
    const double score = collision ? r.scores->collision[h] : r.scores->l2[h];
    if (!std::isfinite(score) || (collision && score <= 0)) continue;
    ranked.push_back({i, score});
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [driving](const RankedResult& a, const RankedResult& b) {
                     return driving ? a.score < b.score : a.score > b.score;
                   });
  return ranked;
}

}  // namespace gw::eval
