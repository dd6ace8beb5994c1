#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gw/eval/frame_result.hpp"

namespace gw::eval {

// The failure finder over an evaluation's per-frame results (eval --per-frame, eval merge):
// the worst frames of one row across every scene of the run.
enum class ResultCriterion {
  Collision,  // the fraction of planned steps that collide, up to the horizon
  L2,         // the mean L2 up to the horizon
  Pdms,       // NAVSIM's driving score (eval --score navsim): lowest first, below 1 only
  Epdms,
  SubScore  // + a score::SubScore: that sub-score, lowest first, below 1 only
};
inline constexpr int kResultCriteria = 4 + 10;  // Collision .. Epdms, then the ten sub-scores
std::string_view criterion_name(int c);         // "collision", "l2", "pdms", "epdms", "nc", ...
// A driving-score criterion ranks the lowest first; its RankedResult::score is the value.
bool is_driving_criterion(int c);

struct RankedResult {
  std::size_t index;  // into the results
  double score;
};

// The rows (methods) of the results, in the order they first appear.
std::vector<std::string> result_methods(const std::vector<FrameResult>& results);

// `method`'s scored frames worst first at `horizon_s` (1..6), ties in file order; for Collision
// only the frames that collide.
std::vector<RankedResult> rank_results(const std::vector<FrameResult>& results,
                                       const std::string& method, int criterion, int horizon_s);
inline std::vector<RankedResult> rank_results(const std::vector<FrameResult>& results,
                                              const std::string& method, ResultCriterion c,
                                              int horizon_s) {
  return rank_results(results, method, static_cast<int>(c), horizon_s);
}

}  // namespace gw::eval
