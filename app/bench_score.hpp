#pragma once

#include "gw/scene.hpp"

namespace gw::app {

// `gwdebug bench --score`: NAVSIM's driving score of one frame (the log's observation, PDM-Closed's
// 15 proposals, the human for the filter, then one plan: constant velocity), median over `repeat`
// runs per frame, on the frame given or every frame the score can take. One thread. Prints a table
// (or one JSON line); returns the exit code.
int run_score_bench(const Scene& scene, int frame, int repeat, int warmup, bool json);

}  // namespace gw::app
