#include <gtest/gtest.h>

#include <cmath>

#include "gw/score/comfort.hpp"

using namespace gw;
using namespace gw::score;

namespace {

// States every 0.1 s with longitudinal acceleration a(t) from speed v0, heading turning at
// `yaw_rate`.
sim::EgoTrajectory drive(int n, double v0, double (*accel)(double), double yaw_rate = 0.0) {
  sim::EgoTrajectory s(static_cast<std::size_t>(n));
  double v = v0, x = 0, h = 0;
  for (int i = 0; i < n; ++i) {
    const double t = i * 0.1;
    auto& e = s[static_cast<std::size_t>(i)];
    e.x = x;
    e.heading = h;
    e.vx = v;
    e.ax = accel(t);
    e.angular_velocity = yaw_rate;
    v += e.ax * 0.1;
    x += v * 0.1;
    h += yaw_rate * 0.1;
  }
  return s;
}

double none(double) {
  return 0.0;
}
double hard_brake(double) {
  return -6.0;
}
double zig_zag(double t) {
  return std::fmod(t, 1.0) < 0.5 ? 3.0 : -3.0;
}

}  // namespace

TEST(Comfort, SteadyDrivingIsComfortableInBothVersions) {
  const auto s = drive(41, 10, none);
  for (ComfortVersion v : {ComfortVersion::V1, ComfortVersion::V2}) {
    const auto r = check_comfort(comfort_series(s, 0.1, v, sim::VehicleParameters::pacifica()));
    EXPECT_TRUE(r.comfortable);
    EXPECT_TRUE(r.violations.empty());
  }
}

TEST(Comfort, HardBrakingBreaksTheLongitudinalBound) {
  const auto s = drive(41, 20, hard_brake);
  for (ComfortVersion v : {ComfortVersion::V1, ComfortVersion::V2}) {
    const auto r = check_comfort(comfort_series(s, 0.1, v, sim::VehicleParameters::pacifica()));
    ASSERT_FALSE(r.comfortable);
    EXPECT_EQ(r.violations.front().quantity, ComfortQuantity::LonAccel);
    EXPECT_NEAR(r.violations.front().value, -6.0, 1e-6);
    EXPECT_EQ(r.violations.front().bound, -4.05);
  }
}

// v1.1 fits one quadratic over the whole 4 s: a fast zig-zag averages out there, while v2's
// 8-sample window sees it (the shared notes' "a fast zig-zag can pass v1 comfort").
TEST(Comfort, AFastZigZagPassesV1ButNotV2) {
  const auto s = drive(41, 10, zig_zag);
  const auto vehicle = sim::VehicleParameters::pacifica();
  const auto v1 = check_comfort(comfort_series(s, 0.1, ComfortVersion::V1, vehicle));
  const auto v2 = check_comfort(comfort_series(s, 0.1, ComfortVersion::V2, vehicle));
  for (const auto& v : v1.violations) {
    EXPECT_NE(v.quantity, ComfortQuantity::LonAccel) << "v1 fits one quadratic";
  }
  ASSERT_FALSE(v2.comfortable);
}

TEST(Comfort, ExtendedComfortComparesTheOverlapOfConsecutivePlans) {
  const auto steady = drive(41, 10, none);
  const auto again = extended_comfort(steady, steady, 5, 0.1);
  EXPECT_TRUE(again.comfortable);
  EXPECT_NEAR(again.rms_acceleration, 0.0, 1e-9);
  const auto braking = drive(41, 10, [](double) { return -2.0; });
  const auto changed = extended_comfort(braking, steady, 5, 0.1);
  EXPECT_FALSE(changed.comfortable);
  EXPECT_NEAR(changed.rms_acceleration, 2.0, 1e-6);
  EXPECT_GT(changed.rms_acceleration, kEcAcceleration);
}
