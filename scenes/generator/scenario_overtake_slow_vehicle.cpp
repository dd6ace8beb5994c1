#include <cmath>

#include "clutter.hpp"
#include "scenarios.hpp"

namespace gw::gen {

// A two-lane one-way road with gentle bends. A slow truck holds up the right lane; the ego
// waits for a gap in the faster left lane, passes and moves back right.
Scene build_overtake_slow_vehicle(const ScenarioRequest& r) {
  Rng rng(r.seed);
  const double lane_w = 3.5;
  const std::vector<double> lanes = {0.0, lane_w};
  std::map<std::string, double> k;
  k["slow_speed"] = r.randomized ? rng.uniform(4, 11) : 8;
  k["ego_speed"] = r.randomized ? rng.uniform(13, 20) : 16;
  k["slow_ahead"] = r.randomized ? rng.uniform(20, 60) : 35;
  k["left_lane_gap"] = r.randomized ? rng.uniform(25, 90) : 40;
  k["bend"] = r.randomized ? rng.uniform(-0.4, 0.4) : 0.25;
  k["slow_is_cyclist"] = r.randomized ? (rng.chance(0.3) ? 1 : 0) : 0;

  Simulation sim;
  sim.paths.push_back(PathBuilder(0, 0, 0, 2.0)
                          .straight(250)
                          .arc(500, k["bend"])
                          .straight(150)
                          .arc(500, -k["bend"])
                          .straight(500)
                          .build());
  const Path& road = sim.paths[0];
  Ids ids;
  const double ego_s = 120;
  Vehicle ego = make_ego(0, ego_s, 0, k["ego_speed"] * 0.8, k["ego_speed"]);
  ego.lanes = lanes;
  ego.auto_lane_change = true;
  ego.politeness = 0.2;
  sim.vehicles.push_back(ego);

  const bool cyclist = k["slow_is_cyclist"] > 0.5;
  Vehicle slow = make_vehicle(rng, ids, cyclist ? AgentClass::Bicycle : AgentClass::Truck, 0,
                              ego_s + k["slow_ahead"], 0, k["slow_speed"]);
  if (!cyclist) slow.size = {rng.uniform(8.5, 10.0), 2.5, 3.4};
  slow.v = k["slow_speed"];
  sim.vehicles.push_back(slow);
  const double slow_s = slow.s;

  // Faster traffic in the left lane; vehicles in the right lane far ahead of the truck.
  populate_lane(sim, rng, ids,
                {0,
                 lane_w,
                 -400,
                 road.length() - 40,
                 k["left_lane_gap"] * 0.6,
                 k["left_lane_gap"] * 1.5,
                 k["ego_speed"] + 3,
                 1.5,
                 0.05,
                 {{ego_s - 12, ego_s + 12}},
                 lanes,
                 0.0});
  populate_lane(
      sim, rng, ids,
      {0, 0.0, slow_s + 80, road.length() - 40, 40, 90, k["ego_speed"], 1.0, 0.1, {}, lanes, 0.3});
  populate_lane(sim, rng, ids,
                {0, 0.0, -300, ego_s - 30, 30, 60, k["ego_speed"], 1.0, 0.1, {}, lanes, 0.5});

  MapBuilder map;
  const auto lane_ids = add_one_way_road(map, road, lanes, lane_w, 0, road.length(), 19.4);
  map.route({lane_ids[0]});
  RecordingSpec spec;
  spec.name = r.name;
  spec.description = r.description;
  if (r.randomized)
    add_corpus_clutter(sim, rng, ids,
                       {.s_from = ego_s - 20,
                        .s_to = ego_s + 450,
                        .right_kerb = -lane_w / 2,
                        .left_kerb = 1.5 * lane_w},
                       spec, k);
  spec.provenance = provenance("overtake_slow_vehicle", r.seed, r.randomized, k);
  return record_scene(sim, spec, map.take(), map.take_graph());
}

}  // namespace gw::gen
