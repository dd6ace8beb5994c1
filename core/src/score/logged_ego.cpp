#include "gw/score/logged_ego.hpp"

#include <algorithm>
#include <cmath>

#include "gw/score/observation.hpp"

namespace gw::score {

namespace {

double wrap_angle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

// Heading rate and its rate at frame k from the frames around it.
void yaw_rates(const Scene& scene, std::size_t k, double& rate, double& accel) {
  const double p = scene.period;
  const double h = scene.frames[k].ego.pose.yaw;
  const bool before = k > 0, after = k + 1 < scene.frames.size();
  const double hb = before ? scene.frames[k - 1].ego.pose.yaw : h;
  const double ha = after ? scene.frames[k + 1].ego.pose.yaw : h;
  const double back = wrap_angle(h - hb) / p, ahead = wrap_angle(ha - h) / p;
  rate = before && after ? (back + ahead) / 2 : before ? back : after ? ahead : 0.0;
  accel = before && after ? (ahead - back) / p : 0.0;
}

sim::EgoSimState interpolate(const sim::EgoSimState& a, const sim::EgoSimState& b, double f) {
  const auto mix = [f](double x, double y) { return x + f * (y - x); };
  sim::EgoSimState s;
  s.x = mix(a.x, b.x);
  s.y = mix(a.y, b.y);
  s.heading = wrap_angle(a.heading + f * wrap_angle(b.heading - a.heading));
  s.vx = mix(a.vx, b.vx);
  s.vy = mix(a.vy, b.vy);
  s.ax = mix(a.ax, b.ax);
  s.ay = mix(a.ay, b.ay);
  s.steering_angle = mix(a.steering_angle, b.steering_angle);
  s.steering_rate = mix(a.steering_rate, b.steering_rate);
  s.angular_velocity = mix(a.angular_velocity, b.angular_velocity);
  s.angular_acceleration = mix(a.angular_acceleration, b.angular_acceleration);
  return s;
}

}  // namespace

sim::EgoSimState logged_ego_state(const Scene& scene, std::size_t frame,
                                  const sim::VehicleParameters& vehicle) {
  const EgoState& e = scene.frames[frame].ego;
  const double c = std::cos(e.pose.yaw), s = std::sin(e.pose.yaw);
  sim::EgoSimState out;
  out.x = e.pose.x;
  out.y = e.pose.y;
  out.heading = e.pose.yaw;
  out.vx = c * e.vx + s * e.vy;
  out.vy = -s * e.vx + c * e.vy;
  out.ax = c * e.ax + s * e.ay;
  out.ay = -s * e.ax + c * e.ay;
  yaw_rates(scene, frame, out.angular_velocity, out.angular_acceleration);
  if (out.vx > 0.5) {
    out.steering_angle = std::clamp(std::atan(out.angular_velocity * vehicle.wheel_base / out.vx),
                                    -1.0471975511965976, 1.0471975511965976);
  }
  return out;
}

sim::EgoTrajectory logged_history(const Scene& scene, std::size_t frame,
                                  const sim::VehicleParameters& vehicle) {
  sim::EgoTrajectory out;
  if (frame == 0) return out;
  const double period = scene.period;
  const double earliest = -std::min(1.5, static_cast<double>(frame) * period);
  // np.arange(start, end, 0.1)[:-1]: every 0.1 s from the start, the last before now dropped.
  const int count = static_cast<int>(std::ceil(-earliest / kScoreDt - 1e-9));
  for (int i = 0; i + 1 < count; ++i) {
    const double t = earliest + i * kScoreDt;  // seconds before now (negative)
    const double back = -t / period;           // frames before now
    const auto j = static_cast<std::size_t>(std::floor(back + 1e-9));
    const double f = back - static_cast<double>(j);
    const sim::EgoSimState later = logged_ego_state(scene, frame - j, vehicle);
    if (f < 1e-9 || j + 1 > frame) {
      out.push_back(later);
      continue;
    }
    const sim::EgoSimState earlier = logged_ego_state(scene, frame - j - 1, vehicle);
    out.push_back(interpolate(earlier, later, 1.0 - f));
  }
  return out;
}

std::vector<Pose> plan_poses(const std::vector<Point2>& points) {
  std::vector<Pose> out;
  if (points.empty()) return out;
  std::vector<Point2> q{{0, 0}};
  q.insert(q.end(), points.begin(), points.end());
  const bool standing = std::hypot(points.back().x, points.back().y) < 0.5;
  double yaw = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point2& a = q[k];
    const Point2& b = k + 1 < points.size() ? q[k + 2] : q[k + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    if (!standing && std::hypot(dx, dy) > 0.01) yaw = std::atan2(dy, dx);
    out.push_back({points[k].x, points[k].y, yaw});
  }
  return out;
}

std::vector<Pose> logged_future_poses(const Scene& scene, std::size_t frame) {
  const Pose& o = scene.frames[frame].ego.pose;
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  std::vector<Pose> out;
  for (const Pose& p : scene.frames[frame].ego.future) {
    const double dx = p.x - o.x, dy = p.y - o.y;
    out.push_back({c * dx + s * dy, -s * dx + c * dy, wrap_angle(p.yaw - o.yaw)});
  }
  return out;
}

sim::EgoTrajectory plan_reference(const sim::EgoSimState& initial, const std::vector<Pose>& plan,
                                  double period) {
  // Knots: the initial state at 0 s, then plan pose k at (k + 1) periods, in the scene frame.
  const double c = std::cos(initial.heading), s = std::sin(initial.heading);
  std::vector<Pose> knots{{initial.x, initial.y, initial.heading}};
  for (const Pose& p : plan) {
    knots.push_back({initial.x + c * p.x - s * p.y, initial.y + s * p.x + c * p.y,
                     wrap_angle(initial.heading + p.yaw)});
  }
  sim::EgoTrajectory out(kScorePoses + 1);
  out[0] = initial;
  const double last = static_cast<double>(knots.size() - 1) * period;
  for (int i = 1; i <= kScorePoses; ++i) {
    const double t = std::min(i * kScoreDt, last);
    const auto k =
        std::min(static_cast<std::size_t>(std::floor(t / period + 1e-9)), knots.size() - 1);
    const double f = k + 1 < knots.size() ? t / period - static_cast<double>(k) : 0.0;
    const Pose& a = knots[k];
    const Pose& b = knots[std::min(k + 1, knots.size() - 1)];
    sim::EgoSimState& r = out[static_cast<std::size_t>(i)];
    r.x = a.x + f * (b.x - a.x);
    r.y = a.y + f * (b.y - a.y);
    r.heading = wrap_angle(a.yaw + f * wrap_angle(b.yaw - a.yaw));
  }
  return out;
}

}  // namespace gw::score
