#include <cmath>
#include <numbers>

#include "clutter.hpp"
#include "scenarios.hpp"

namespace gw::gen {

// An urban two-way street with a zebra crossing. Groups of pedestrians cross from both sides;
// the ego has to stop, wait for the last of them and move off again.
Scene build_pedestrian_crossing(const ScenarioRequest& r) {
  Rng rng(r.seed);
  const double lane_w = 3.5;
  std::map<std::string, double> k;
  k["crossing_x"] = r.randomized ? rng.uniform(80, 160) : 120;
  k["ego_speed"] = r.randomized ? rng.uniform(7, 13) : 10;
  k["first_group_time"] = r.randomized ? rng.uniform(1, 9) : 5;
  k["second_group_delay"] = r.randomized ? rng.uniform(1, 7) : 3.5;
  k["group_size"] = r.randomized ? rng.integer(1, 5) : 3;
  k["oncoming_gap"] = r.randomized ? rng.uniform(25, 80) : 45;

  Simulation sim;
  const double x0 = -50, len = 500;
  sim.paths.push_back(PathBuilder(x0, -lane_w / 2, 0).straight(len).build());
  sim.paths.push_back(PathBuilder(x0 + len, lane_w / 2, std::numbers::pi).straight(len).build());
  const double cx = k["crossing_x"];

  Ids ids;
  sim.vehicles.push_back(make_ego(0, 30 - x0, 0, k["ego_speed"], k["ego_speed"] + 1));
  Vehicle behind = make_vehicle(rng, ids, AgentClass::Car, 0, 30 - x0 - 30, 0, k["ego_speed"] + 1);
  sim.vehicles.push_back(behind);
  populate_lane(sim, rng, ids, {0, 0, -300, 30 - x0 - 60, 20, 45, 11, 1, 0.1, {}, {}, 0});
  populate_lane(sim, rng, ids, {0, 0, 30 - x0 + 60, len, 30, 60, 11, 1, 0.1, {}, {}, 0});
  populate_lane(
      sim, rng, ids,
      {1, 0, -300, len, k["oncoming_gap"] * 0.6, k["oncoming_gap"] * 1.4, 11, 1, 0.1, {}, {}, 0});

  // Crossing pedestrians: approach along the sidewalk, wait at the kerb if needed, cross, walk on.
  const double side = 6.0, kerb = 3.5;
  auto crossing = [&](double t_start, double dir, double x_offset) {
    const double x = cx + x_offset;
    const double y_from = -dir * side, y_to = dir * side;
    const double approach = rng.uniform(3, 8);
    std::vector<Point2> route = {
        {x - dir * approach, y_from}, {x, y_from}, {x, y_to}, {x + dir * 15, y_to}};
    const double speed = rng.uniform(1.1, 1.7);
    const double curb = approach + (side - kerb) - 0.3;
    Pedestrian p = make_pedestrian(rng, ids, route, curb, t_start, speed);
    p.spawn_time = t_start - curb / speed - rng.uniform(0, 1.5);
    sim.pedestrians.push_back(p);
  };
  const int group = static_cast<int>(k["group_size"]);
  for (int i = 0; i < group; ++i) crossing(k["first_group_time"] + 0.4 * i, +1, -1.2 + 0.9 * i);
  for (int i = 0; i < std::max(1, group - 1); ++i) {
    crossing(k["first_group_time"] + k["second_group_delay"] + 0.5 * i, -1, 1.0 - 0.9 * i);
  }
  // People on the sidewalks who do not cross, and a cyclist riding against the ego's direction.
  for (int i = 0; i < 5; ++i) {
    const double y = (i % 2 ? 1 : -1) * rng.uniform(5.2, 7.0);
    const double xs = rng.uniform(0, 250);
    const double dir = rng.chance(0.5) ? 1 : -1;
    Pedestrian p =
        make_pedestrian(rng, ids, {{xs, y}, {xs + dir * 40, y}}, -1, 0, rng.uniform(1.0, 1.6));
    sim.pedestrians.push_back(p);
  }
  Vehicle cyclist = make_vehicle(rng, ids, AgentClass::Bicycle, 1, 60, -1.0, 5.0);
  sim.vehicles.push_back(cyclist);

  MapBuilder map;
  map.centerline(sim.paths[0], 0, 0, len);
  map.centerline(sim.paths[1], 0, 0, len);
  map.divider(sim.paths[0], lane_w / 2, 0, len);
  map.boundary(sim.paths[0], -lane_w / 2, 0, len);
  map.boundary(sim.paths[0], 1.5 * lane_w, 0, len);
  map.crosswalk(sim.paths[0], cx - x0, 4.0, 1.5 * lane_w, -lane_w / 2);
  map.stop_line(sim.paths[0], cx - x0 - 3.0, lane_w / 2, -lane_w / 2);
  map.stop_line(sim.paths[1], len - (cx - x0) - 3.0, lane_w / 2, -lane_w / 2);
  const auto eastbound = map.lane(sim.paths[0], 0, 0, len, lane_w, 13.9);
  const auto westbound = map.lane(sim.paths[1], 0, 0, len, lane_w, 13.9);
  map.opposite(eastbound, westbound);
  map.road_area(sim.paths[0], -lane_w / 2, 1.5 * lane_w, 0, len);
  map.route({eastbound});
  RecordingSpec spec;
  spec.name = r.name;
  spec.description = r.description;
  if (r.randomized)
    add_corpus_clutter(sim, rng, ids,
                       {.s_from = 50 - x0,
                        .s_to = 260 - x0,
                        .right_kerb = -lane_w / 2,
                        .left_kerb = 1.5 * lane_w,
                        .pavement = true},
                       spec, k);
  spec.provenance = provenance("pedestrian_crossing", r.seed, r.randomized, k);
  return record_scene(sim, spec, map.take(), map.take_graph());
}

}  // namespace gw::gen
