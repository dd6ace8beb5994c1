#pragma once

#include <string>

#include "gw/score/comfort.hpp"
#include "gw/score/observation.hpp"
#include "gw/score/pdm_scorer.hpp"

namespace gw::score {

// The words the Driving score panel and eval's per-frame file give for a failed sub-score, e.g.
// "front-left corner leaves the drivable area at 2.3 s (0.4 m)". Times are seconds from now.
std::string collision_reason(const CollisionEvent& e, const Observation& obs, double score);
std::string off_road_reason(const OffRoadEvent& e);
std::string oncoming_reason(const OncomingEvent& e);
std::string red_light_reason(const RedLightEvent& e);
std::string ttc_reason(const TtcEvent& e, const Observation& obs);
std::string progress_reason(double progress_m, double pdm_closed_m);
std::string lane_keeping_reason(const LaneKeepingEvent& e);
std::string comfort_reason(const ComfortViolation& v);
std::string extended_comfort_reason(const ExtendedComfort& e);

std::string track_name(const TrackInfo& t);  // "car #21"
std::string corner_name(int corner);         // "front-left", ...

}  // namespace gw::score
