#pragma once

// Perception-like clutter for corpus scenes, where ECIG's neighbour selection has something to
// choose from: static objects and pedestrians beside the road that the traffic ignores, and
// detection noise (jitter, scores, short-lived false positives) on the recorded agents.

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>

#include "gw/scene.hpp"
#include "rng.hpp"
#include "scenario_common.hpp"

namespace gw::gen {

// A stretch of the ego's road and its kerbs (lateral offsets on `path`; NaN: no usable kerb on
// that side, e.g. where a ramp joins).
struct RoadsideSite {
  int path = 0;
  double s_from = 0, s_to = 0;
  double right_kerb = std::numeric_limits<double>::quiet_NaN();
  double left_kerb = std::numeric_limits<double>::quiet_NaN();
  bool parked_rows = true;
  bool works_zone = true;
  bool pavement = false;  // pedestrians walk along the kerbs (urban roads)
};

// Parked rows, a works zone (cones on the edge line, barriers and a construction vehicle behind
// it) and pavement pedestrians, each drawn with some probability; what was drawn goes into
// `knobs` for the provenance.
void add_roadside_clutter(Simulation& sim, Rng& rng, Ids& ids, const RoadsideSite& site,
                          std::map<std::string, double>& knobs);

// Draws a scene's detection noise (about one scene in three stays clean) into spec.detections.
void draw_detection_noise(Rng& rng, RecordingSpec& spec, std::map<std::string, double>& knobs);

// Both of the above: what every corpus scene gets.
void add_corpus_clutter(Simulation& sim, Rng& rng, Ids& ids, const RoadsideSite& site,
                        RecordingSpec& spec, std::map<std::string, double>& knobs);

}  // namespace gw::gen
