#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gw/score/driving_score.hpp"

namespace gw::eval {

// One frame's NAVSIM driving score as eval keeps it (--score navsim): the sub-scores after v2's
// human filter (C is v1.1's comfort), v1.1's progress and time to collision that PDMS uses, both
// aggregates, which sub-scores the filter set to 1, and the first failure in words.
struct DrivingScores {
  std::array<std::optional<double>, score::kSubScores> sub;
  std::optional<double> ep_v1, ttc_v1;
  std::optional<double> pdms, epdms;
  std::string filtered;  // "dac;lk"
  std::string reason;    // "dac: front-left corner leaves the drivable area at 2.3 s (0.4 m)"

  std::optional<double>& operator[](score::SubScore s) { return sub[static_cast<int>(s)]; }
  const std::optional<double>& operator[](score::SubScore s) const {
    return sub[static_cast<int>(s)];
  }
};

DrivingScores driving_scores(const score::PlanScore& p);

// Extended comfort between consecutive frames of one planner: sets EC and recomputes EPDMS.
void set_extended_comfort(DrivingScores& d, bool comfortable, const std::string& why);
// EPDMS from the sub-scores (what the scene can say), as score::PlanScore::epdms.
std::optional<double> epdms_of(const DrivingScores& d);

// The means over a row's scored frames (each over the frames where it applies), and how many.
struct DrivingMeans {
  std::array<double, score::kSubScores> sub{};  // NaN where no frame could say
  double pdms = 0, epdms = 0;
  int frames = 0;
};
std::optional<DrivingMeans> driving_means(const std::vector<const DrivingScores*>& frames);

}  // namespace gw::eval
