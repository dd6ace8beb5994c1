#include "gw/score/comfort.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "gw/score/savitzky_golay.hpp"

namespace gw::score {

namespace {

using Series = std::vector<double>;

Series rounded(Series v) {
  for (double& x : v) x = round_to(x, 8);
  return v;
}

// savgol_filter with the window shortened to the series, as NAVSIM's min(window, n_time).
Series smooth(const Series& x, int window, int polyorder, int deriv = 0, double delta = 1.0) {
  const int w = std::min(window, static_cast<int>(x.size()));
  return rounded(savgol_filter(x, w, polyorder, deriv, delta));
}

// pdm_comfort_metrics._phase_unwrap: successive differences within pi.
Series unwrapped_headings(const sim::EgoTrajectory& s) {
  Series h(s.size());
  double adjust = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) adjust += std::nearbyint((s[i].heading - s[i - 1].heading) / (2 * std::numbers::pi));
    h[i] = s[i].heading - 2 * std::numbers::pi * adjust;
  }
  return h;
}

template <class F>
Series column(const sim::EgoTrajectory& s, F f) {
  Series out(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) out[i] = f(s[i]);
  return out;
}

Series magnitude_acceleration(const sim::EgoTrajectory& s) {
  return column(s, [](const sim::EgoSimState& e) { return std::hypot(e.ax, e.ay); });
}

// Jerk: the acceleration smoothed over 8 samples, then differentiated over `window`.
Series jerk_of(const Series& acceleration, int window, double dt) {
  return smooth(smooth(acceleration, 8, 2), window, 2, 1, dt);
}

Series yaw_rate(const Series& headings, double dt) {
  return smooth(headings, 5, 2, 1, dt);
}

}  // namespace

std::string_view to_string(ComfortQuantity q) {
  switch (q) {
    case ComfortQuantity::LonAccel:
      return "longitudinal acceleration";
    case ComfortQuantity::LatAccel:
      return "lateral acceleration";
    case ComfortQuantity::Jerk:
      return "jerk";
    case ComfortQuantity::LonJerk:
      return "longitudinal jerk";
    case ComfortQuantity::YawAccel:
      return "yaw acceleration";
    case ComfortQuantity::YawRate:
      return "yaw rate";
  }
  return "?";
}

std::string_view unit_of(ComfortQuantity q) {
  switch (q) {
    case ComfortQuantity::LonAccel:
    case ComfortQuantity::LatAccel:
      return "m/s²";
    case ComfortQuantity::Jerk:
    case ComfortQuantity::LonJerk:
      return "m/s³";
    case ComfortQuantity::YawAccel:
      return "rad/s²";
    case ComfortQuantity::YawRate:
      return "rad/s";
  }
  return "";
}

ComfortBound bound_of(ComfortQuantity q) {
  switch (q) {
    case ComfortQuantity::LonAccel:
      return {-4.05, 2.40};
    case ComfortQuantity::LatAccel:
      return {-4.89, 4.89};
    case ComfortQuantity::Jerk:
      return {-8.37, 8.37};
    case ComfortQuantity::LonJerk:
      return {-4.13, 4.13};
    case ComfortQuantity::YawAccel:
      return {-1.93, 1.93};
    case ComfortQuantity::YawRate:
      return {-0.95, 0.95};
  }
  return {0, 0};
}

ComfortSeries comfort_series(const sim::EgoTrajectory& s, double dt, ComfortVersion version,
                             const sim::VehicleParameters& vehicle) {
  ComfortSeries out;
  if (s.size() < 2) return out;
  auto& v = out.values;
  const int n = static_cast<int>(s.size());
  const Series ax = column(s, [](const sim::EgoSimState& e) { return e.ax; });
  const Series ay = column(s, [](const sim::EgoSimState& e) { return e.ay; });
  const Series headings = unwrapped_headings(s);
  if (version == ComfortVersion::V1) {
    v[static_cast<int>(ComfortQuantity::LonAccel)] = smooth(ax, n, 2);
    v[static_cast<int>(ComfortQuantity::LatAccel)] = smooth(ay, n, 2);
    v[static_cast<int>(ComfortQuantity::Jerk)] = jerk_of(magnitude_acceleration(s), n, dt);
    v[static_cast<int>(ComfortQuantity::LonJerk)] = jerk_of(ax, n, dt);
  } else {
    // The acceleration at the box centre, d ahead of the rear axle (nuPlan's
    // get_acceleration_shifted adds d·ω² and d·α along the displacement, both to x).
    const double d = vehicle.rear_axle_to_center();
    const Series center_ax = column(s, [d](const sim::EgoSimState& e) {
      return e.ax + d * e.angular_velocity * e.angular_velocity + d * e.angular_acceleration;
    });
    v[static_cast<int>(ComfortQuantity::LonAccel)] = smooth(center_ax, 8, 2);
    v[static_cast<int>(ComfortQuantity::LatAccel)] = smooth(ay, 8, 2);
    v[static_cast<int>(ComfortQuantity::Jerk)] = jerk_of(magnitude_acceleration(s), 15, dt);
    v[static_cast<int>(ComfortQuantity::LonJerk)] = jerk_of(center_ax, 15, dt);
  }
  v[static_cast<int>(ComfortQuantity::YawAccel)] = smooth(headings, 5, 3, 2, dt);
  v[static_cast<int>(ComfortQuantity::YawRate)] = yaw_rate(headings, dt);
  return out;
}

ComfortResult check_comfort(const ComfortSeries& series) {
  ComfortResult r;
  for (int q = 0; q < kComfortQuantities; ++q) {
    const auto quantity = static_cast<ComfortQuantity>(q);
    const ComfortBound b = bound_of(quantity);
    const Series& v = series.values[q];
    std::optional<ComfortViolation> worst;
    double worst_excess = -1;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] > b.min && v[i] < b.max) continue;
      const double excess = std::max(b.min - v[i], v[i] - b.max);
      if (!worst || excess > worst_excess) {
        worst_excess = excess;
        worst = ComfortViolation{quantity, i, v[i], v[i] <= b.min ? b.min : b.max};
      }
    }
    if (worst) r.violations.push_back(*worst);
  }
  r.comfortable = r.violations.empty();
  return r;
}

ExtendedComfort extended_comfort(const sim::EgoTrajectory& current,
                                 const sim::EgoTrajectory& previous, int offset, double dt) {
  ExtendedComfort r;
  const int n = static_cast<int>(std::min(current.size(), previous.size())) - offset;
  if (offset < 0 || n < 2) return r;
  const sim::EgoTrajectory a(current.begin(), current.begin() + n);
  const sim::EgoTrajectory b(previous.begin() + offset, previous.begin() + offset + n);
  struct Features {
    Series acceleration, jerk, yaw_rate, yaw_accel;
  };
  const auto features = [dt](const sim::EgoTrajectory& s) {
    const Series h = unwrapped_headings(s);
    const Series acc = magnitude_acceleration(s);
    return Features{smooth(acc, 8, 2), jerk_of(acc, 15, dt), yaw_rate(h, dt),
                    smooth(h, 5, 2, 2, dt)};
  };
  const Features fa = features(a), fb = features(b);
  const auto rms = [](const Series& x, const Series& y) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
    return std::sqrt(s / static_cast<double>(x.size()));
  };
  r.rms_acceleration = rms(fa.acceleration, fb.acceleration);
  r.rms_jerk = rms(fa.jerk, fb.jerk);
  r.rms_yaw_rate = rms(fa.yaw_rate, fb.yaw_rate);
  r.rms_yaw_accel = rms(fa.yaw_accel, fb.yaw_accel);
  r.comfortable = r.rms_acceleration <= kEcAcceleration && r.rms_jerk <= kEcJerk &&
                  r.rms_yaw_rate <= kEcYawRate && r.rms_yaw_accel <= kEcYawAccel;
  return r;
}

}  // namespace gw::score
