#include "gw/debug/failure_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gw::debug {

double failure_score(const FrameStats& st, FailureCriterion c, int steps) {
  switch (c) {
    case FailureCriterion::Collision:
      return st.plan ? metrics::collision_up_to(*st.plan, steps) : -1;
    case FailureCriterion::L2:
      return st.plan ? metrics::l2_up_to(*st.plan, steps) : -1;
    case FailureCriterion::AttentionEntropy:
      return st.attention_entropy;
    case FailureCriterion::AlphaCollapse:
      return st.alpha_collapse;
    case FailureCriterion::StaticAttention:
      return st.static_attention_agent >= 0 ? st.static_attention : -1;
    case FailureCriterion::UnseenCollision:  // the nearer the unseen partner, the worse
      return st.unseen_collision_m >= 0 ? 1.0 / (1.0 + st.unseen_collision_m) : -1;
    case FailureCriterion::Pdms:  // how far below 1
      return st.pdms && *st.pdms < 1 ? 1.0 - *st.pdms : -1;
    case FailureCriterion::Epdms:
      return st.epdms && *st.epdms < 1 ? 1.0 - *st.epdms : -1;
  }
  return -1;
}

std::string failure_score_text(const FrameStats& st, FailureCriterion c, double score) {
  char buf[64];
  if (c == FailureCriterion::StaticAttention) {
    std::snprintf(buf, sizeof buf, "%.2f #%lld", score,
                  static_cast<long long>(st.static_attention_agent));
  } else if (c == FailureCriterion::UnseenCollision) {
    std::snprintf(buf, sizeof buf, "#%lld %.1f m",
                  static_cast<long long>(st.unseen_collision_agent), st.unseen_collision_m);
  } else if (c == FailureCriterion::Pdms || c == FailureCriterion::Epdms) {
    std::snprintf(buf, sizeof buf, "%.3f", 1.0 - score);  // the score itself
  } else {
    std::snprintf(buf, sizeof buf, "%.3f", score);
  }
  return buf;
}

std::vector<int> rank_failures(const std::vector<FrameStats>& stats, const std::vector<char>& done,
                               FailureCriterion c, int steps) {
  const bool only_scored = c == FailureCriterion::StaticAttention ||
                           c == FailureCriterion::UnseenCollision || c == FailureCriterion::Pdms ||
                           c == FailureCriterion::Epdms;
  std::vector<int> order;
  for (std::size_t f = 0; f < stats.size() && f < done.size(); ++f) {
    if (done[f] && (!only_scored || failure_score(stats[f], c, steps) >= 0))
      order.push_back(static_cast<int>(f));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return failure_score(stats[static_cast<std::size_t>(a)], c, steps) >
           failure_score(stats[static_cast<std::size_t>(b)], c, steps);
  });
  return order;
}

int failure_horizon_seconds(int horizon_steps, double period) {
  return std::clamp(static_cast<int>(horizon_steps * period + 1e-9), 1, 6);
}

}  // namespace gw::debug
