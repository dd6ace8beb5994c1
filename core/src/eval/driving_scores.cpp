#include "gw/eval/driving_scores.hpp"

#include <cmath>

namespace gw::eval {

using score::SubScore;

DrivingScores driving_scores(const score::PlanScore& p) {
  DrivingScores d;
  for (int i = 0; i < score::kSubScores; ++i) {
    const score::SubScoreValue& v = p.sub[static_cast<std::size_t>(i)];
    d.sub[static_cast<std::size_t>(i)] = v.value;
    if (v.human_filtered) {
      d.filtered += (d.filtered.empty() ? "" : ";") +
                    std::string(score::column_name(static_cast<SubScore>(i)));
    }
    if (d.reason.empty() && v.value && *v.value < 1 && !v.why.empty())
      d.reason = std::string(score::column_name(static_cast<SubScore>(i))) + ": " + v.why;
  }
  d.ep_v1 = p.ep_v1;
  d.ttc_v1 = p.ttc_v1;
  d.pdms = p.pdms;
  d.epdms = p.epdms;
  return d;
}

std::optional<double> epdms_of(const DrivingScores& d) {
  double product = 1, sum = 0, weights = 0;
  for (SubScore s : {SubScore::NC, SubScore::DAC, SubScore::DDC, SubScore::TLC})
    product *= d[s].value_or(1.0);
  const std::pair<SubScore, double> weighted[] = {{SubScore::EP, score::kWeightEp},
                                                  {SubScore::TTC, score::kWeightTtc},
                                                  {SubScore::LK, score::kWeightLk},
                                                  {SubScore::HC, score::kWeightHc},
                                                  {SubScore::EC, score::kWeightEc}};
  for (const auto& [s, w] : weighted) {
    if (!d[s]) continue;
    sum += w * *d[s];
    weights += w;
  }
  if (weights <= 0) return std::nullopt;
  return product * sum / weights;
}

void set_extended_comfort(DrivingScores& d, bool comfortable, const std::string& why) {
  d[SubScore::EC] = comfortable ? 1.0 : 0.0;
  if (!comfortable && d.reason.empty()) d.reason = "ec: " + why;
  d.epdms = epdms_of(d);
}

std::optional<DrivingMeans> driving_means(const std::vector<const DrivingScores*>& frames) {
  if (frames.empty()) return std::nullopt;
  DrivingMeans m;
  std::array<int, score::kSubScores> count{};
  int pdms_n = 0, epdms_n = 0;
  for (const DrivingScores* d : frames) {
    for (std::size_t i = 0; i < d->sub.size(); ++i) {
      if (!d->sub[i]) continue;
      m.sub[i] += *d->sub[i];
      ++count[i];
    }
    if (d->pdms) m.pdms += *d->pdms, ++pdms_n;
    if (d->epdms) m.epdms += *d->epdms, ++epdms_n;
  }
  for (std::size_t i = 0; i < m.sub.size(); ++i)
    m.sub[i] = count[i] ? m.sub[i] / count[i] : std::nan("");
  m.pdms = pdms_n ? m.pdms / pdms_n : std::nan("");
  m.epdms = epdms_n ? m.epdms / epdms_n : std::nan("");
  m.frames = static_cast<int>(frames.size());
  return m;
}

}  // namespace gw::eval
