#include "gw/metrics/kinematics.hpp"

#include <cmath>

namespace gw::metrics {

SpeedProfile speed_profile(const std::vector<Point2>& points, const Point2& start, double period,
                           double v0) {
  SpeedProfile p;
  Point2 prev = start;
  double v_prev = v0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double v = std::hypot(points[k].x - prev.x, points[k].y - prev.y) / period;
    p.time.push_back(static_cast<double>(k + 1) * period);
    p.speed.push_back(v);
    p.acceleration.push_back((v - v_prev) / period);
    prev = points[k];
    v_prev = v;
  }
  return p;
}

SpeedProfile ground_truth_profile(const Scene& scene, std::size_t frame) {
  const EgoState& e = scene.frames.at(frame).ego;
  std::vector<Point2> pts;
  for (const Pose& q : e.future) pts.push_back({q.x, q.y});
  return speed_profile(pts, {e.pose.x, e.pose.y}, scene.period, std::hypot(e.vx, e.vy));
}

}  // namespace gw::metrics
