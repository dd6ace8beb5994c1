#pragma once

#include <vector>

#include "gw/scene.hpp"

namespace gw::metrics {

// Speed and acceleration along a trajectory sampled every `period` seconds, starting from the
// ego's current position (the origin of the points' frame) at speed v0: speed[k] is the mean speed
// over step k (m/s), acceleration[k] its change from the step before, over one period (m/s²; the
// first against v0).
struct SpeedProfile {
  std::vector<double> time;  // (k + 1) * period, seconds
  std::vector<double> speed, acceleration;
};

SpeedProfile speed_profile(const std::vector<Point2>& points, const Point2& start, double period,
                           double v0);

// The recorded ego's own profile over its ground-truth future in frame k.
SpeedProfile ground_truth_profile(const Scene& scene, std::size_t frame);

}  // namespace gw::metrics
