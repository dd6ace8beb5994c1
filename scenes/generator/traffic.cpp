#include "traffic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gw::gen {

namespace {

constexpr double kLateralMargin = 0.3;
constexpr double kComfortLateralAccel = 2.0;
constexpr double kCurveDecel = 1.5;
constexpr double kStartThreshold = 0.4;  // m/s², acceleration needed to move off

double smoothstep5(double u) {
  return u * u * u * (10 - 15 * u + 6 * u * u);
}
double smoothstep5_rate(double u) {
  return 30 * u * u * (1 - u) * (1 - u);
}

}  // namespace

double Idm::accel(double v, double gap, double dv, double v0_eff) const {
  const double vref = std::max(v0_eff, 0.5);
  const double free = 1.0 - std::pow(v / vref, 4);
  double interaction = 0;
  if (gap < 1e8) {
    const double g = std::max(gap, 0.1);
    const double s_star = s0 + std::max(0.0, v * T + v * dv / (2 * std::sqrt(a * b)));
    interaction = (s_star / g) * (s_star / g);
  }
  return std::clamp(a * (free - interaction), -9.0, a);
}

Pose Simulation::vehicle_pose(const Vehicle& v) const {
  Pose p = paths[v.path].pose_at(v.s, v.d);
  if (std::fabs(v.lateral_rate) > 1e-9)
    p.yaw = wrap_angle(p.yaw + std::atan2(v.lateral_rate, std::max(v.v, 0.5)));
  return p;
}

void Simulation::velocity_of(const Vehicle& v, double& vx, double& vy) const {
  const Pose base = paths[v.path].pose_at(v.s, v.d);
  vx = v.v * std::cos(base.yaw) - v.lateral_rate * std::sin(base.yaw);
  vy = v.v * std::sin(base.yaw) + v.lateral_rate * std::cos(base.yaw);
}

const Vehicle& Simulation::ego() const {
  for (const auto& v : vehicles) {
    if (v.ego) return v;
  }
  throw std::logic_error("simulation has no ego vehicle");
}

double Simulation::curve_speed(const Vehicle& me) const {
  const Path& p = paths[me.path];
  double allowed = 1e9;
  for (double ds = 0; ds <= 70; ds += 2.0) {
    const double k = std::fabs(p.curvature_at(me.s + ds));
    if (k < 1e-4) continue;
    const double vc = std::sqrt(kComfortLateralAccel / k);
    allowed = std::min(allowed, std::sqrt(vc * vc + 2 * kCurveDecel * ds));
  }
  return allowed;
}

bool Simulation::conflict_clear(const YieldRule& r) const {
  for (const auto& j : vehicles) {
    if (!j.active || j.path != r.other_path) continue;
    const double dist = r.s_conflict_other - j.s;
    if (dist < -(j.size.length / 2 + 4)) continue;   // already through
    if (dist < j.size.length / 2 + 4) return false;  // in the conflict zone
    if (dist / std::max(j.v, 1.0) < r.gap_time) return false;
  }
  return true;
}

Simulation::Gap Simulation::leader(const Vehicle& me, double my_d, double t) const {
  Gap best;
  const Path& path = paths[me.path];
  const Pose mp = vehicle_pose(me);
  auto consider = [&](double gap, double speed) {
    if (gap < best.gap) best = {gap, std::max(0.0, speed)};
  };
  for (const auto& j : vehicles) {
    if (!j.active || &j == &me) continue;
    const Pose jp = vehicle_pose(j);
    if (std::hypot(jp.x - mp.x, jp.y - mp.y) > 150) continue;
    double lat, ds, target_lat;
    if (j.path == me.path) {
      lat = j.d;
      ds = j.s - me.s;
      target_lat = j.lane_change ? j.lane_change->to : j.d;
    } else {
      auto pr = path.project({jp.x, jp.y}, me.s - 10, me.s + 140);
      if (!pr || std::fabs(pr->lateral) > 12) continue;
      lat = pr->lateral;
      ds = pr->s - me.s;
      target_lat = lat;
    }
    if (ds <= 0) continue;
    const double half = (me.size.width + j.size.width) / 2 + kLateralMargin;
    const double gap = ds - (me.size.length + j.size.length) / 2;
    const double heading = path.pose_at(me.s + ds).yaw;
    const double speed = j.v * std::cos(jp.yaw - heading);
    if (std::fabs(lat - my_d) < half) {
      consider(std::max(gap, 0.2), speed);
    } else if (std::fabs(target_lat - my_d) < half && gap > 0) {
      consider(gap, speed);  // announced lane change into this lane
    }
  }
  for (const auto& p : pedestrians) {
    if (!p.active) continue;
    const Pose pp = p.path.pose_at(p.s);
    if (std::hypot(pp.x - mp.x, pp.y - mp.y) > 90) continue;
    for (double tau = 0; tau <= 3.0; tau += 0.5) {
      const double s_ahead = std::min(p.s + p.current_speed * tau, p.path.length());
      const Pose q = p.path.pose_at(s_ahead);
      auto pr = path.project({q.x, q.y}, me.s, me.s + 90);
      if (!pr || std::fabs(pr->lateral - my_d) > me.size.width / 2 + 1.0) continue;
      const double ds = pr->s - me.s;
      if (ds <= 0) continue;
      consider(ds - me.size.length / 2 - 1.5, 0.0);
    }
  }
  for (const auto& r : me.merges) {
    if (me.s > r.s_merge_mine + 5) continue;
    for (const auto& j : vehicles) {
      if (!j.active || j.path != r.other_path || std::fabs(j.d - r.other_lateral) > 1.0) continue;
      if (j.s < r.s_merge_other - r.horizon || j.s > r.s_merge_other) continue;
      const double ds = r.s_merge_mine - (r.s_merge_other - j.s) - me.s;
      if (ds <= 0) continue;
      consider(std::max(ds - (me.size.length + j.size.length) / 2, 0.3), j.v);
    }
  }
  // Virtual obstacles (hold points, stop lines) sit s0 beyond the line so the front stops on it.
  if (me.stop_s) consider(*me.stop_s - me.s - me.size.length / 2 + me.idm.s0, 0.0);
  for (std::size_t i = 0; i < me.yields.size(); ++i) {
    const YieldRule& r = me.yields[i];
    if (me.yield_committed.size() > i && me.yield_committed[i]) continue;
    const double front_gap = r.s_stop - me.s - me.size.length / 2;
    if (front_gap < -0.5) continue;
    if (!conflict_clear(r)) consider(front_gap + me.idm.s0, 0.0);
  }
  for (const SignalRule& sig : me.signals) {
    const double front_gap = sig.s_line - me.s - me.size.length / 2;
    if (front_gap < -1.0 || !sig.is_red(t)) continue;
    // Too close to stop when it turned red: drive through.
    if (front_gap < me.v * me.v / (2 * 3.5) && me.v > 2.0) continue;
    consider(std::max(front_gap, 0.0) - 0.5 + me.idm.s0, 0.0);
  }
  return best;
}

double Simulation::accel_of(const Vehicle& me, double t) const {
  const Gap g = leader(me, me.d, t);
  const double v0 = std::min(me.idm.v0, curve_speed(me));
  return me.idm.accel(me.v, g.gap, me.v - g.speed, v0);
}

void Simulation::decide_lane_change(Vehicle& me, double t) {
  if (!me.auto_lane_change || me.lane_change || me.lanes.size() < 2 || t < me.next_decision) return;
  me.next_decision = t + 1.0;
  std::size_t k = 0;
  for (std::size_t i = 1; i < me.lanes.size(); ++i) {
    if (std::fabs(me.lanes[i] - me.d) < std::fabs(me.lanes[k] - me.d)) k = i;
  }
  const double v0 = std::min(me.idm.v0, curve_speed(me));
  const Gap cur = leader(me, me.d, t);
  const double acc_cur = me.idm.accel(me.v, cur.gap, me.v - cur.speed, v0);
  double best_incentive = 0;
  std::optional<double> best_target;
  for (int dir : {+1, -1}) {
    const int k2 = static_cast<int>(k) + dir;
    if (k2 < 0 || k2 >= static_cast<int>(me.lanes.size())) continue;
    const double d2 = me.lanes[static_cast<std::size_t>(k2)];
    const Gap lead = leader(me, d2, t);
    if (lead.gap < 4) continue;
    const double acc_new = me.idm.accel(me.v, lead.gap, me.v - lead.speed, v0);
    bool safe = true;
    double follower_loss = 0;
    for (const auto& j : vehicles) {
      if (!j.active || &j == &me || j.path != me.path) continue;
      const double half = (me.size.width + j.size.width) / 2 + kLateralMargin;
      const double jl = j.lane_change ? j.lane_change->to : j.d;
      if (std::fabs(j.d - d2) >= half && std::fabs(jl - d2) >= half) continue;
      const double ds = me.s - j.s;
      const double gap = ds - (me.size.length + j.size.length) / 2;
      if (ds < 0) continue;  // ahead: covered by the leader check
      if (gap < std::max(4.0, 0.8 * j.v)) {
        safe = false;
        break;
      }
      const double acc_f = j.idm.accel(j.v, gap, j.v - me.v, j.idm.v0);
      if (acc_f < -2.5) {
        safe = false;
        break;
      }
      follower_loss = std::max(follower_loss, -std::min(acc_f, 0.0));
    }
    if (!safe) continue;
    const double bias = dir < 0 ? 0.45 : -0.1;  // keep right unless passing pays off
    const double incentive = acc_new - acc_cur - me.politeness * follower_loss + bias;
    if (incentive > 0.35 && incentive > best_incentive) {
      best_incentive = incentive;
      best_target = d2;
    }
  }
  if (best_target) me.lane_change = Vehicle::LaneChange{me.d, *best_target, t, me.ego ? 4.5 : 4.0};
}

bool Simulation::pedestrian_may_cross(const Pedestrian& p) const {
  const Pose entry = p.path.pose_at(p.s_curb + 2.0);
  for (const auto& j : vehicles) {
    if (!j.active || j.parked) continue;
    auto pr = paths[j.path].project({entry.x, entry.y}, j.s - 10, j.s + 100);
    if (!pr || std::fabs(pr->lateral - j.d) > 4.0) continue;
    const double dist = pr->s - j.s - j.size.length / 2;
    if (dist < -j.size.length - 2) continue;  // already past
    if (dist < 1.0) return false;             // on the crossing
    const double braking = j.v * j.v / (2 * 2.5);
    if (dist < braking + 4.0 && j.v > 0.5) return false;
  }
  return true;
}

void Simulation::step(double t) {
  for (auto& v : vehicles) {
    if (!v.active && !v.finished && t >= v.spawn_time) {
      v.active = true;
      v.yield_committed.assign(v.yields.size(), false);
    }
  }
  for (auto& p : pedestrians) {
    if (!p.active && !p.finished && t >= p.spawn_time) p.active = true;
  }
  for (auto& v : vehicles) {
    if (!v.active) continue;
    while (v.next_speed_event < v.speed_events.size() &&
           v.speed_events[v.next_speed_event].t <= t) {
      const SpeedEvent& e = v.speed_events[v.next_speed_event++];
      if (e.v0 <= 0) {
        v.stop_s = v.s + std::max(4.0, v.v * v.v / (2 * 1.8)) + v.size.length / 2;
      } else {
        v.stop_s.reset();
        v.idm.v0 = e.v0;
      }
    }
    while (v.next_lane_change_event < v.lane_change_events.size() &&
           v.lane_change_events[v.next_lane_change_event].t <= t) {
      const LaneChangeEvent& e = v.lane_change_events[v.next_lane_change_event++];
      v.lane_change = Vehicle::LaneChange{v.d, e.lateral, t, e.duration};
    }
    for (std::size_t i = 0; i < v.yields.size(); ++i) {
      const YieldRule& r = v.yields[i];
      if (!v.yield_committed[i] && v.v > 0.5 && v.s + v.size.length / 2 > r.s_stop - 1.0 &&
          conflict_clear(r)) {
        v.yield_committed[i] = true;
      }
      if (!v.yield_committed[i] && v.s + v.size.length / 2 > r.s_stop + 0.5)
        v.yield_committed[i] = true;
    }
  }
  for (auto& v : vehicles) {
    if (v.active && !v.parked) decide_lane_change(v, t);
  }
  std::vector<double> acc(vehicles.size(), 0.0);
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const Vehicle& v = vehicles[i];
    if (v.active && !v.parked) acc[i] = accel_of(v, t);
  }
  std::vector<bool> may_cross(pedestrians.size(), false);
  for (std::size_t i = 0; i < pedestrians.size(); ++i) {
    const Pedestrian& p = pedestrians[i];
    if (p.active && p.s_curb >= 0 && p.s <= p.s_curb + 1e-9 && t >= p.start_time) {
      may_cross[i] = pedestrian_may_cross(p);
    }
  }
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    Vehicle& v = vehicles[i];
    if (!v.active || v.parked) continue;
    double vx0 = 0, vy0 = 0;
    if (v.ego) velocity_of(v, vx0, vy0);
    // Standing vehicles wait until the way ahead has clearly opened instead of creeping.
    if (v.v < 0.05 && acc[i] < kStartThreshold) acc[i] = 0.0;
    double v_new = std::max(0.0, v.v + acc[i] * dt);
    if (v_new < 0.05 && acc[i] < 0) v_new = 0.0;
    v.s += 0.5 * (v.v + v_new) * dt;
    v.v = v_new;
    v.accel = acc[i];
    if (v.lane_change) {
      const auto& lc = *v.lane_change;
      const double u = std::clamp((t + dt - lc.t0) / lc.duration, 0.0, 1.0);
      v.d = lc.from + (lc.to - lc.from) * smoothstep5(u);
      v.lateral_rate = (lc.to - lc.from) * smoothstep5_rate(u) / lc.duration;
      if (u >= 1.0) {
        v.d = lc.to;
        v.lateral_rate = 0;
        v.lane_change.reset();
      }
    }
    if (v.ego) {
      double vx1 = 0, vy1 = 0;
      velocity_of(v, vx1, vy1);
      ego_accel_x = (vx1 - vx0) / dt;
      ego_accel_y = (vy1 - vy0) / dt;
    }
    if (!v.ego && v.s > paths[v.path].length()) {
      v.active = false;
      v.finished = true;
    }
  }
  for (std::size_t i = 0; i < pedestrians.size(); ++i) {
    Pedestrian& p = pedestrians[i];
    if (!p.active) continue;
    double next = p.s + p.speed * dt;
    if (p.s_curb >= 0 && p.s <= p.s_curb + 1e-9 && next > p.s_curb && !may_cross[i])
      next = p.s_curb;
    p.current_speed = (next - p.s) / dt;
    p.s = next;
    if (p.s >= p.path.length()) {
      p.active = false;
      p.finished = true;
    }
  }
}

std::vector<AgentSnapshot> Simulation::snapshot() const {
  std::vector<AgentSnapshot> out;
  for (const auto& v : vehicles) {
    if (!v.active) continue;
    AgentSnapshot a{v.id, v.cls, v.size, vehicle_pose(v), 0, 0, v.ego};
    velocity_of(v, a.vx, a.vy);
    out.push_back(a);
  }
  for (const auto& p : pedestrians) {
    if (!p.active) continue;
    const Pose pose = p.path.pose_at(p.s);
    out.push_back({p.id, p.cls, p.size, pose, p.current_speed * std::cos(pose.yaw),
                   p.current_speed * std::sin(pose.yaw), false});
  }
  return out;
}

}  // namespace gw::gen
