#pragma once

#include "gw/closedloop/run_summary.hpp"
#include "gw/scene.hpp"

namespace gw::viewer {

// The open scene's closed-loop summary (null when it is not a run), parsed once per scene: the
// scene view and the timeline ask every frame. UI thread only.
const closedloop::RunSummary* cached_run_summary(const Scene& scene);

}  // namespace gw::viewer
