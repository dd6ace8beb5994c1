#include <algorithm>
#include <cmath>

#include "clutter.hpp"
#include "scenarios.hpp"

namespace gw::gen {

// A dense two-way urban street lined with parked cars. The queue ahead of the ego stops and
// starts at two traffic signals, oncoming traffic is dense, and a pedestrian
// steps out between parked cars while the queue is stopped.
Scene build_urban_stop_and_go(const ScenarioRequest& r) {
  Rng rng(r.seed);
  const double lane_w = 3.5, parking = 2.3;
  std::map<std::string, double> k;
  k["bend"] = r.randomized ? rng.uniform(-0.5, 0.5) : 0.3;
  k["cycle"] = r.randomized ? rng.uniform(5, 9) : 8;
  k["queue_length"] = r.randomized ? rng.integer(1, 6) : 2;
  k["parked_share"] = r.randomized ? rng.uniform(0.3, 0.9) : 0.7;
  k["second_signal_offset"] = r.randomized ? rng.uniform(0, 12) : 11;
  k["jaywalker"] = r.randomized ? (rng.chance(0.5) ? 1 : 0) : 1;

  Simulation sim;
  sim.paths.push_back(
      PathBuilder(0, 0, 0, 1.0).straight(120).arc(220, k["bend"]).straight(380).build());
  sim.paths.push_back(reversed_offset(sim.paths[0], lane_w));
  const Path& east = sim.paths[0];
  Ids ids;
  sim.vehicles.push_back(make_ego(0, 0, 0, 0, 12));

  // Two signals ahead with offset cycles; the queue in front stops and goes with them.
  const double c = k["cycle"];
  std::vector<SignalRule> signals;
  for (int i = 0; i < 2; ++i) {
    SignalRule sig;
    sig.s_line = (i == 0 ? 80.0 : 105.0) + (r.randomized ? rng.uniform(-10, 30) * i : 0.0);
    const double offset = i == 0 ? -kWarmup : k["second_signal_offset"];
    for (double t0 = offset; t0 < 30; t0 += 2.3 * c) sig.red.push_back({t0, t0 + c});
    signals.push_back(sig);
  }
  const auto with_signals = [&](Vehicle v) {
    v.signals = signals;
    return v;
  };
  sim.vehicles.back() = with_signals(sim.vehicles.back());
  // The queue stands at the first red light when the recording starts, the ego at its tail.
  double front = signals[0].s_line - 1.0;
  const int queue = static_cast<int>(k["queue_length"]);
  for (int i = 0; i < queue; ++i) {
    const AgentClass cls = i == queue - 2 ? AgentClass::Bus : sample_vehicle_class(rng, 0.05);
    Vehicle v = make_vehicle(rng, ids, cls, 0, 0, 0, 11);
    v.s = front - v.size.length / 2;
    v.v = 0;
    front -= v.size.length + rng.uniform(2.0, 3.0);
    sim.vehicles.push_back(with_signals(v));
  }
  const double ego_s = front - 4.084 / 2;
  sim.vehicles.front().s = ego_s;
  Vehicle behind = make_vehicle(rng, ids, AgentClass::Car, 0, ego_s - 7, 0, 11);
  behind.v = 0;
  sim.vehicles.push_back(with_signals(behind));
  populate_lane(sim, rng, ids,
                {1, 0, -200, sim.paths[1].length() - 30, 6, 16, 9, 1.5, 0.08, {}, {}, 0});

  // Parked cars along both kerbs, with gaps.
  const double park_d = -(lane_w / 2 + parking / 2);
  for (int side = 0; side < 2; ++side) {
    const int p = side;
    double ps = 10;
    while (ps < sim.paths[p].length() - 10) {
      if (rng.chance(k["parked_share"])) {
        Vehicle v = make_parked(rng, ids, p, ps, park_d);
        ps += v.size.length + rng.uniform(1.0, 2.5);
        sim.vehicles.push_back(v);
      } else {
        ps += rng.uniform(5, 12);
      }
    }
  }
  for (int i = 0; i < 6; ++i) {
    const double d = (i % 2 ? 1 : -1) * rng.uniform(0, 1) +
                     (i % 2 ? lane_w * 1.5 + parking + 1.5 : -(lane_w / 2 + parking + 1.5));
    const double s0 = rng.uniform(0, 300);
    std::vector<Point2> route = east.offset_points(d, s0, s0 + 50, 2.0);
    if (rng.chance(0.5)) std::reverse(route.begin(), route.end());
    sim.pedestrians.push_back(make_pedestrian(rng, ids, route, -1, 0, rng.uniform(1.0, 1.5)));
  }
  if (k["jaywalker"] > 0.5) {
    const double js = ego_s + 45;
    std::vector<Point2> route = {
        {east.pose_at(js, -(lane_w / 2 + parking + 1.0)).x,
         east.pose_at(js, -(lane_w / 2 + parking + 1.0)).y},
        {east.pose_at(js, -lane_w / 2 - 0.3).x, east.pose_at(js, -lane_w / 2 - 0.3).y},
        {east.pose_at(js + 2, 1.5 * lane_w + parking + 1.0).x,
         east.pose_at(js + 2, 1.5 * lane_w + parking + 1.0).y}};
    Pedestrian p = make_pedestrian(rng, ids, route, parking + 0.7 - 0.3, 2.2 * k["cycle"], 1.4);
    sim.pedestrians.push_back(p);
  }

  MapBuilder map;
  map.centerline(east, 0, 0, east.length());
  map.centerline(sim.paths[1], 0, 0, sim.paths[1].length());
  map.divider(east, lane_w / 2, 0, east.length());
  map.divider(east, -lane_w / 2, 0, east.length());
  map.divider(east, 1.5 * lane_w, 0, east.length());
  map.boundary(east, -(lane_w / 2 + parking), 0, east.length());
  map.boundary(east, 1.5 * lane_w + parking, 0, east.length());
  // The lane graph: the eastbound lane is cut at each stop line by a short connector through the
  // junction it guards, which the light controls; the westbound lane runs through.
  constexpr double kLimit = 13.9, kJunction = 6.0;
  const double right_kerb = -(lane_w / 2 + parking), left_kerb = 1.5 * lane_w + parking;
  const auto westbound = map.lane(sim.paths[1], 0, 0, sim.paths[1].length(), lane_w, kLimit);
  std::vector<std::int64_t> route;
  double s_from = 0;
  for (const auto& sig : signals) {
    const double s_end = std::min(sig.s_line + kJunction, east.length());
    route.push_back(map.lane(east, 0, s_from, sig.s_line, lane_w, kLimit));
    route.push_back(map.lane(east, 0, sig.s_line, s_end, lane_w, kLimit, true));
    map.area(AreaKind::Intersection, [&] {
      std::vector<Point2> ring = east.offset_points(left_kerb, sig.s_line, s_end, 1.0);
      const auto back = east.offset_points(right_kerb, sig.s_line, s_end, 1.0);
      ring.insert(ring.end(), back.rbegin(), back.rend());
      return ring;
    }());
    sim.signal_heads.push_back(
        {map.stop_line(east, sig.s_line, lane_w / 2, -lane_w / 2), sig, {route.back()}});
    s_from = s_end;
  }
  route.push_back(map.lane(east, 0, s_from, east.length(), lane_w, kLimit));
  for (std::size_t i = 0; i + 1 < route.size(); ++i) map.connect(route[i], route[i + 1]);
  for (std::int64_t piece : route) map.opposite(piece, westbound);
  map.road_area(east, right_kerb, left_kerb, 0, east.length());
  map.route(route);
  RecordingSpec spec;
  spec.name = r.name;
  spec.description = r.description;
  if (r.randomized)
    add_corpus_clutter(sim, rng, ids,
                       {.s_from = ego_s - 30,
                        .s_to = ego_s + 180,
                        .right_kerb = -(lane_w / 2 + parking),
                        .left_kerb = 1.5 * lane_w + parking,
                        .parked_rows = false,
                        .works_zone = false,
                        .pavement = true},
                       spec, k);
  spec.provenance = provenance("urban_stop_and_go", r.seed, r.randomized, k);
  return record_scene(sim, spec, map.take(), map.take_graph());
}

}  // namespace gw::gen
