#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gw/scene.hpp"

namespace gw::closedloop {

// What a run scene (run_scene.hpp) says about its run, read back from its provenance: for the
// window's ghost of the logged ego, the timeline's infraction marks and the Closed loop panel.
struct RunSummary {
  std::string source_scene, planner, mode;
  std::size_t start_frame = 0;
  std::optional<double> cls;
  std::vector<std::pair<std::string, std::optional<double>>> scores;  // column name, value
  double divergence_m = 0, divergence_max_m = 0;
  struct Event {
    std::size_t frame = 0;
    int step = 0;
    std::string metric, what;
  };
  std::vector<Event> infractions;
  std::vector<Pose> logged_ego;  // per frame of the run scene
  std::string error;
};

// The summary of a scene written by a closed-loop run; empty for any other scene (or one whose
// provenance is not a run's).
std::optional<RunSummary> run_summary(const Scene& scene);

}  // namespace gw::closedloop
