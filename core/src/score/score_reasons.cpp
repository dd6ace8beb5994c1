#include "gw/score/score_reasons.hpp"

#include <cmath>
#include <cstdio>

namespace gw::score {

namespace {

std::string fixed(double v, int digits = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string at_time(int step) {
  return "at " + fixed(step * kScoreDt) + " s";
}

}  // namespace

std::string track_name(const TrackInfo& t) {
  std::string name(to_string(t.cls));
  for (char& c : name) c = c == '_' ? ' ' : c;
  return name + " #" + std::to_string(t.id);
}

std::string corner_name(int corner) {
  static const char* const names[] = {"front-left", "rear-left", "rear-right", "front-right"};
  return corner >= 0 && corner < 4 ? names[corner] : "?";
}

std::string collision_reason(const CollisionEvent& e, const Observation& obs, double score) {
  const TrackInfo& t = obs.tracks[static_cast<std::size_t>(e.track)];
  std::string s = "at-fault collision with " + track_name(t) + " " + at_time(e.step) + " (" +
                  std::string(to_string(e.type));
  if (score > 0) s += "; a static object counts 0.5";
  return s + ")";
}

std::string off_road_reason(const OffRoadEvent& e) {
  return corner_name(e.corner) + " corner leaves the drivable area " + at_time(e.step) + " (" +
         fixed(e.outside_m, e.outside_m < 0.1 ? 2 : 1) + " m outside)";
}

std::string oncoming_reason(const OncomingEvent& e) {
  return "drives " + fixed(e.metres) + " m off its route's lanes (oncoming) within 1 s, up to " +
         fixed(e.step * kScoreDt) + " s";
}

std::string red_light_reason(const RedLightEvent& e) {
  return "enters lane #" + std::to_string(e.lane_id) + " on red " + at_time(e.step);
}

std::string ttc_reason(const TtcEvent& e, const Observation& obs) {
  const TrackInfo& t = obs.tracks[static_cast<std::size_t>(e.track)];
  return "TTC " + fixed(e.look_ahead_s) + " s to " + track_name(t) + " " + at_time(e.step) + ", " +
         (e.ahead ? "ahead" : "beside (off its lane)");
}

std::string progress_reason(double progress_m, double pdm_closed_m) {
  return "progress " + fixed(progress_m) + " m, PDM-Closed " + fixed(pdm_closed_m) + " m";
}

std::string lane_keeping_reason(const LaneKeepingEvent& e) {
  return "more than 0.5 m from the centerline for 2 s from " + fixed(e.step * kScoreDt) +
         " s (up to " + fixed(e.max_deviation_m) + " m)";
}

std::string comfort_reason(const ComfortViolation& v) {
  return std::string(to_string(v.quantity)) + " " + fixed(v.value, 2) + " " +
         std::string(unit_of(v.quantity)) + " " + at_time(static_cast<int>(v.index)) + ", bound " +
         fixed(v.bound, 2);
}

std::string extended_comfort_reason(const ExtendedComfort& e) {
  std::string s = "differs from the previous frame's plan:";
  const auto add = [&](const char* what, double v, double bound, const char* unit) {
    if (v > bound)
      s += std::string(" ") + what + " " + fixed(v, 3) + " " + unit + " RMS (bound " +
           fixed(bound, 1) + ")";
  };
  add("acceleration", e.rms_acceleration, kEcAcceleration, "m/s²");
  add("jerk", e.rms_jerk, kEcJerk, "m/s³");
  add("yaw rate", e.rms_yaw_rate, kEcYawRate, "rad/s");
  add("yaw acceleration", e.rms_yaw_accel, kEcYawAccel, "rad/s²");
  return s;
}

}  // namespace gw::score
