#include <cmath>
#include <numbers>

#include "clutter.hpp"
#include "scenarios.hpp"

namespace gw::gen {

namespace {

constexpr double kPi = std::numbers::pi;

// A four-way intersection of two-lane roads centred on the origin; lanes 3.5 m, box |x|,|y| < 7.
void add_intersection_map(MapBuilder& map, double reach) {
  const double edge = 3.5, box = 7.0;
  auto line = [&](MapElementType t, Point2 a, Point2 b) {
    PathBuilder pb(a.x, a.y, std::atan2(b.y - a.y, b.x - a.x), 2.0);
    pb.straight(std::hypot(b.x - a.x, b.y - a.y));
    map.add(t, pb.points());
  };
  using T = MapElementType;
  // Road edges on the four arms and the kerb arcs at the corners.
  for (double sx : {-1.0, 1.0}) {
    line(T::RoadBoundary, {sx * edge, -reach}, {sx * edge, -box});
    line(T::RoadBoundary, {sx * edge, box}, {sx * edge, reach});
    line(T::RoadBoundary, {-reach, sx * edge}, {-box, sx * edge});
    line(T::RoadBoundary, {box, sx * edge}, {reach, sx * edge});
  }
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      std::vector<Point2> arc;
      for (int i = 0; i <= 8; ++i) {
        const double phi = i * (kPi / 2) / 8;
        arc.push_back({sx * (box - 3.5 * std::cos(phi)), sy * (box - 3.5 * std::sin(phi))});
      }
      map.add(T::RoadBoundary, arc);
    }
  }
  line(T::LaneDivider, {0, -reach}, {0, -box - 5});
  line(T::LaneDivider, {0, box + 5}, {0, reach});
  line(T::LaneDivider, {-reach, 0}, {-box - 5, 0});
  line(T::LaneDivider, {box + 5, 0}, {reach, 0});
  // Crosswalks just outside the box, stop lines before them.
  const double cw0 = box + 1.0, cw1 = box + 4.0;
  map.add(T::Crosswalk, {{-edge, -cw1}, {edge, -cw1}, {edge, -cw0}, {-edge, -cw0}});
  map.add(T::Crosswalk, {{-edge, cw0}, {edge, cw0}, {edge, cw1}, {-edge, cw1}});
  map.add(T::Crosswalk, {{-cw1, -edge}, {-cw0, -edge}, {-cw0, edge}, {-cw1, edge}});
  map.add(T::Crosswalk, {{cw0, -edge}, {cw1, -edge}, {cw1, edge}, {cw0, edge}});
  const double sl = cw1 + 0.5;
  line(T::StopLine, {0, -sl}, {edge, -sl});
  line(T::StopLine, {-edge, sl}, {0, sl});
  line(T::StopLine, {-sl, -edge}, {-sl, 0});
  line(T::StopLine, {sl, 0}, {sl, edge});
}

// The intersection's lane graph and surface: an inbound and an outbound lane on each arm and a
// connector for every straight, left and right movement through the box. Returns the route of
// the ego's left turn from the south arm to the west one.
std::vector<std::int64_t> add_intersection_lanes(MapBuilder& map, double reach) {
  const double box = 7.0, half = 1.75, w = 3.5;
  constexpr double kLimit = 13.9;
  struct Arm {
    double heading;  // of the traffic leaving the box along this arm
    std::int64_t in = 0, out = 0;
  };
  // Arms by the direction pointing away from the centre: east, north, west, south.
  std::vector<Arm> arms = {{0}, {kPi / 2}, {kPi}, {-kPi / 2}};
  const auto along = [](double heading, double lon, double lat) {
    return Point2{lon * std::cos(heading) - lat * std::sin(heading),
                  lon * std::sin(heading) + lat * std::cos(heading)};
  };
  for (Arm& a : arms) {
    // Outbound: from the box edge outwards, on the right of the arm's axis.
    const Point2 o0 = along(a.heading, box, -half);
    a.out = map.lane_through(PathBuilder(o0.x, o0.y, a.heading, 2.0).straight(reach - box).points(),
                             w, kLimit, false);
    // Inbound: towards the box, on the other side.
    const Point2 i0 = along(a.heading, reach, half);
    a.in = map.lane_through(
        PathBuilder(i0.x, i0.y, a.heading + kPi, 2.0).straight(reach - box).points(), w, kLimit,
        false);
    map.opposite(a.in, a.out);
    const Point2 r0 = along(a.heading, box, -w), r1 = along(a.heading, reach, -w);
    const Point2 l1 = along(a.heading, reach, w), l0 = along(a.heading, box, w);
    map.area(AreaKind::Road, {r0, r1, l1, l0});
  }
  // The box without the kerbs' quarter circles at its corners.
  std::vector<Point2> ring;
  for (int c = 0; c < 4; ++c) {
    const double heading = c * kPi / 2;  // corner between arm c and arm c + 1
    const Point2 centre = along(heading, box, box);
    for (int i = 0; i <= 8; ++i) {
      const double phi = heading + kPi + kPi / 2 - i * (kPi / 2) / 8;
      ring.push_back({centre.x + 3.5 * std::cos(phi), centre.y + 3.5 * std::sin(phi)});
    }
  }
  map.area(AreaKind::Intersection, ring);

  std::vector<std::int64_t> route;
  for (std::size_t from = 0; from < arms.size(); ++from) {
    const double heading = arms[from].heading + kPi;  // entering the box
    const Point2 start = along(arms[from].heading, box, half);
    for (int turn : {0, 1, -1}) {
      PathBuilder pb(start.x, start.y, heading, 0.5);
      if (turn == 0) pb.straight(2 * box);
      if (turn == 1) pb.arc(box + half, kPi / 2);
      if (turn == -1) pb.arc(box - half, -kPi / 2);
      const std::size_t to = (from + 6 + static_cast<std::size_t>(turn + 4)) % 4;
      const auto connector = map.lane_through(pb.points(), w, kLimit, true);
      map.connect(arms[from].in, connector);
      map.connect(connector, arms[to].out);
      if (from == 3 && turn == 1) route = {arms[from].in, connector, arms[to].out};
    }
  }
  return route;
}

}  // namespace

// The ego comes from the south and turns left across a stream of oncoming traffic with no
// protected phase; it has to wait at the stop line for a large enough gap.
Scene build_unprotected_left_turn(const ScenarioRequest& r) {
  Rng rng(r.seed);
  const double reach = 150;
  std::map<std::string, double> k;
  k["oncoming_speed"] = r.randomized ? rng.uniform(9, 15) : 12;
  k["ego_start"] = r.randomized ? rng.uniform(20, 70) : 30;
  k["gap_time"] = r.randomized ? rng.uniform(4.5, 7.5) : 6.0;
  k["first_gap_at"] = r.randomized ? rng.uniform(4, 16) : 12.0;
  k["headway"] = r.randomized ? rng.uniform(2.4, 3.8) : 3.0;

  Simulation sim;
  // 0: ego, northbound then left (west). 1: southbound oncoming. 2: northbound straight.
  // 3: eastbound, 4: westbound (cross traffic held at a red light).
  sim.paths.push_back(
      PathBuilder(1.75, -120, kPi / 2).straight(113).arc(8.75, kPi / 2).straight(reach).build());
  sim.paths.push_back(PathBuilder(-1.75, 420, -kPi / 2).straight(420 + reach).build());
  sim.paths.push_back(PathBuilder(1.75, -120, kPi / 2).straight(120 + reach).build());
  sim.paths.push_back(PathBuilder(-reach, -1.75, 0).straight(2 * reach).build());
  sim.paths.push_back(PathBuilder(reach, 1.75, kPi).straight(2 * reach).build());
  const double stop_y = -11.5;
  const double s_stop = stop_y + 120;
  const auto conflict = first_crossing(sim.paths[0], sim.paths[1]);
  YieldRule yield{1, s_stop, conflict ? conflict->second : 420, k["gap_time"]};

  Ids ids;
  Vehicle ego = make_ego(0, k["ego_start"], 0, 10, 12);
  ego.yields.push_back(yield);
  sim.vehicles.push_back(ego);
  // A lead car going straight through, and a follower that turns left too.
  Vehicle lead = make_vehicle(rng, ids, AgentClass::Car, 2, k["ego_start"] + 28, 0, 12);
  sim.vehicles.push_back(lead);
  Vehicle follower = make_vehicle(rng, ids, AgentClass::Car, 0, k["ego_start"] - 25, 0, 12);
  follower.yields.push_back(yield);
  sim.vehicles.push_back(follower);

  // Oncoming vehicles timed to pass the conflict point: a dense platoon, then a gap.
  const double v_on = k["oncoming_speed"];
  std::vector<double> pass_times;
  for (double t = 2.5; t < k["first_gap_at"] + 0.01;
       t += k["headway"] * (r.randomized ? rng.uniform(0.8, 1.3) : 1.0)) {
    pass_times.push_back(t);
  }
  double t_next = pass_times.empty() ? 2.5 : pass_times.back() + k["gap_time"] + 6.0;
  for (; t_next < 40; t_next += k["headway"] * (r.randomized ? rng.uniform(0.9, 2.0) : 1.2))
    pass_times.push_back(t_next);
  const double s_conflict = yield.s_conflict_other;
  for (double tp : pass_times) {
    Vehicle v =
        make_vehicle(rng, ids, sample_vehicle_class(rng, 0.08), 1, s_conflict - v_on * tp, 0, v_on);
    v.v = v_on;
    sim.vehicles.push_back(v);
  }
  // Cross traffic waiting at its red light.
  for (int p : {3, 4}) {
    double s = reach - 11.5 - 3.0;
    for (int i = 0; i < 3; ++i) {
      Vehicle v = make_parked(rng, ids, p, s, 0);
      v.parked = true;
      sim.vehicles.push_back(v);
      s -= v.size.length + rng.uniform(2.0, 3.5);
    }
  }
  // Pedestrians walking along the sidewalks.
  for (int i = 0; i < 4; ++i) {
    const double x = (i % 2 ? 1 : -1) * rng.uniform(5.0, 6.5);
    const double y0 = rng.uniform(-80, -20);
    const double dir = i < 2 ? 1 : -1;
    sim.pedestrians.push_back(
        make_pedestrian(rng, ids, {{x, y0}, {x, y0 + dir * 60}}, -1, 0, rng.uniform(1.1, 1.6)));
  }

  MapBuilder map;
  add_intersection_map(map, reach);
  map.centerline(sim.paths[0], 0, 0, sim.paths[0].length());
  map.centerline(sim.paths[1], 0, 0, sim.paths[1].length());
  map.centerline(sim.paths[2], 0, 0, sim.paths[2].length());
  map.centerline(sim.paths[3], 0, 0, sim.paths[3].length());
  map.centerline(sim.paths[4], 0, 0, sim.paths[4].length());
  map.route(add_intersection_lanes(map, reach));
  RecordingSpec spec;
  spec.name = r.name;
  spec.description = r.description;
  if (r.randomized)
    add_corpus_clutter(sim, rng, ids,
                       {.s_from = 0,
                        .s_to = s_stop - 15,
                        .right_kerb = -1.75,
                        .left_kerb = 5.25,
                        .pavement = true},
                       spec, k);
  spec.provenance = provenance("unprotected_left_turn", r.seed, r.randomized, k);
  return record_scene(sim, spec, map.take(), map.take_graph());
}

}  // namespace gw::gen
