#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "gw/scene.hpp"
#include "path.hpp"

namespace gw::gen {

// Intelligent Driver Model parameters (Treiber et al.).
struct Idm {
  double v0 = 13.0;  // desired speed, m/s
  double T = 1.4;    // time headway, s
  double a = 1.5;    // maximum acceleration, m/s²
  double b = 2.0;    // comfortable deceleration, m/s²
  double s0 = 2.0;   // jam distance, m
  double accel(double v, double gap, double dv, double v0_eff) const;
};

// Wait before `s_stop` until the vehicles on another path leave a gap of `gap_time` seconds at
// the conflict point (unprotected turns).
struct YieldRule {
  int other_path = 0;
  double s_stop = 0;
  double s_conflict_other = 0;
  double gap_time = 6.0;
};

// Zipper merge: vehicles on another path (at lateral `other_lateral`) that have not reached the
// merge point are treated as if they were on this path, at the same distance before the merge.
struct MergeRule {
  int other_path = 0;
  double other_lateral = 0;
  double s_merge_mine = 0;
  double s_merge_other = 0;
  double horizon = 120.0;
};

// A traffic signal's stop line on the vehicle's path and the intervals during which it is red.
// A vehicle that can still stop comfortably when the light turns red stops at the line.
struct SignalRule {
  double s_line = 0;
  std::vector<std::pair<double, double>> red;  // [begin, end) in simulation seconds
  bool is_red(double t) const {
    for (const auto& [a, b] : red) {
      if (t >= a && t < b) return true;
    }
    return false;
  }
};

// A traffic light the recording reports: the stop line it controls and its red phases. It shows
// yellow for kYellowSeconds before each red.
struct SignalHead {
  static constexpr double kYellowSeconds = 2.0;
  std::int64_t stop_line_id = 0;
  SignalRule rule;
  std::vector<std::int64_t> lane_ids;  // the lanes past the stop line that the light controls
  SignalState state_at(double t) const {
    if (rule.is_red(t)) return SignalState::Red;
    return rule.is_red(t + kYellowSeconds) ? SignalState::Yellow : SignalState::Green;
  }
};

struct SpeedEvent {
  double t = 0;
  double v0 = 0;  // new desired speed; 0 means come to a stop where comfortable and hold
};

struct LaneChangeEvent {
  double t = 0;
  double lateral = 0;  // target offset on the vehicle's path
  double duration = 3.0;
};

struct Vehicle {
  std::int64_t id = 0;
  AgentClass cls = AgentClass::Car;
  BoxSize size{4.5, 1.9, 1.6};
  bool ego = false;
  bool parked = false;
  int path = 0;
  double s = 0, v = 0, d = 0;
  Idm idm;
  std::vector<double> lanes;  // lateral offsets it may change between (sorted, rightmost first)
  bool auto_lane_change = false;
  double politeness = 0.3;
  std::vector<YieldRule> yields;
  std::vector<MergeRule> merges;
  std::vector<SignalRule> signals;
  std::vector<SpeedEvent> speed_events;
  std::vector<LaneChangeEvent> lane_change_events;
  double spawn_time = -1e9;  // enters the simulation at this time

  // state managed by the simulation
  bool active = false;
  bool finished = false;
  std::optional<double> stop_s;  // hold point from a stop event
  struct LaneChange {
    double from, to, t0, duration;
  };
  std::optional<LaneChange> lane_change;
  double next_decision = 0;
  double accel = 0;
  double lateral_rate = 0;
  std::size_t next_speed_event = 0;
  std::size_t next_lane_change_event = 0;
  std::vector<bool> yield_committed;
};

struct Pedestrian {
  std::int64_t id = 0;
  AgentClass cls = AgentClass::Pedestrian;
  BoxSize size{0.7, 0.7, 1.75};
  Path path;
  double s = 0;
  double speed = 1.4;
  double s_curb = -1;  // waits here (kerb) until start_time and a safe gap; < 0: never waits
  double start_time = 0;
  double spawn_time = -1e9;
  bool active = false;
  bool finished = false;
  double current_speed = 0;
};

struct AgentSnapshot {
  std::int64_t id;
  AgentClass cls;
  BoxSize size;
  Pose pose;
  double vx, vy;
  bool ego;
};

// Deterministic fixed-step traffic simulation: IDM car following, MOBIL-style lane changes,
// gap acceptance at unprotected turns, zipper merges, pedestrians on crosswalks.
class Simulation {
 public:
  std::vector<Path> paths;
  std::vector<Vehicle> vehicles;
  std::vector<Pedestrian> pedestrians;
  std::vector<SignalHead> signal_heads;  // recorded per frame; vehicles obey their own SignalRules
  double dt = 0.05;

  void step(double t);
  std::vector<AgentSnapshot> snapshot() const;
  Pose vehicle_pose(const Vehicle& v) const;
  const Vehicle& ego() const;
  double ego_accel_x = 0, ego_accel_y = 0;

 private:
  struct Gap {
    double gap = 1e9;
    double speed = 0;
  };
  Gap leader(const Vehicle& me, double my_d, double t) const;
  double accel_of(const Vehicle& me, double t) const;
  void decide_lane_change(Vehicle& me, double t);
  bool conflict_clear(const YieldRule& r) const;
  bool pedestrian_may_cross(const Pedestrian& p) const;
  double curve_speed(const Vehicle& me) const;
  void velocity_of(const Vehicle& v, double& vx, double& vy) const;
};

}  // namespace gw::gen
