#pragma once

// Small scenes built in memory for the driving-score tests: a straight road along +x.

#include <vector>

#include "gw/scene.hpp"

namespace gw::score_test {

// A road from x = -100 to 300: lanes 3.5 m wide centred on y = 0 (the route, eastbound) and
// y = 3.5 (westbound, oncoming), one drivable-area rectangle over both; `frames` frames 0.5 s
// apart with the ego at the rear axle `x0 + v t`, heading +x.
inline Scene straight_road(int frames = 12, double v = 10.0, double x0 = 0.0) {
  Scene s;
  s.name = "straight";
  s.period = 0.5;
  s.future_steps = 12;
  s.drivable_area.push_back(
      {0, AreaKind::Road, {{-100, -1.75}, {300, -1.75}, {300, 5.25}, {-100, 5.25}}});
  Lane east;
  east.id = 100;
  east.centerline = {{-100, 0}, {300, 0}};
  east.left_boundary = {{-100, 1.75}, {300, 1.75}};
  east.right_boundary = {{-100, -1.75}, {300, -1.75}};
  east.speed_limit = 15.0;
  Lane west;
  west.id = 101;
  west.centerline = {{300, 3.5}, {-100, 3.5}};
  west.left_boundary = {{300, 1.75}, {-100, 1.75}};
  west.right_boundary = {{300, 5.25}, {-100, 5.25}};
  east.left = LaneNeighbour{101, false};
  west.left = LaneNeighbour{100, false};
  s.lanes = {east, west};
  s.route = {100};
  for (int k = 0; k < frames; ++k) {
    Frame f;
    f.timestamp = k * s.period;
    f.ego.pose = {x0 + v * f.timestamp, 0, 0};
    f.ego.vx = v;
    for (int j = 1; j <= s.future_steps; ++j)
      f.ego.future.push_back({x0 + v * (f.timestamp + j * s.period), 0, 0});
    s.frames.push_back(f);
  }
  return s;
}

// An agent of class `cls` at (x, y) moving at vx along x in every frame (its box 4.5 x 1.9 m).
inline void add_agent(Scene& s, std::int64_t id, AgentClass cls, double x, double y, double vx,
                      BoxSize size = {4.5, 1.9, 1.6}) {
  for (Frame& f : s.frames) {
    AgentState a;
    a.id = id;
    a.cls = cls;
    a.size = size;
    a.pose = {x + vx * f.timestamp, y, 0};
    a.vx = vx;
    for (int j = 1; j <= s.future_steps; ++j)
      a.future.push_back({x + vx * (f.timestamp + j * s.period), y, 0});
    f.agents.push_back(a);
  }
}

// A plan in ego coordinates at constant speed v along x (T points, one per period).
inline std::vector<Pose> straight_plan(double v, int steps = 12, double period = 0.5,
                                       double y = 0.0) {
  std::vector<Pose> p;
  for (int k = 1; k <= steps; ++k) p.push_back({v * k * period, y, 0});
  return p;
}

}  // namespace gw::score_test
