#include <cmath>

#include "clutter.hpp"
#include "scenarios.hpp"

namespace gw::gen {

// Three-lane highway; a faster car in the left lane overtakes the ego and cuts in close ahead,
// then slows down, so the ego has to brake.
Scene build_highway_cut_in(const ScenarioRequest& r) {
  Rng rng(r.seed);
  const double lane_w = 3.6;
  const std::vector<double> lanes = {0.0, lane_w, 2 * lane_w};
  std::map<std::string, double> k;
  k["curve"] = r.randomized ? rng.uniform(-0.3, 0.3) : 0.12;
  k["ego_speed"] = r.randomized ? rng.uniform(20, 30) : 25;
  k["cut_in_time"] = r.randomized ? rng.uniform(4, 10) : 6.5;
  k["cut_in_gap"] = r.randomized ? rng.uniform(6, 20) : 9;
  k["cut_in_duration"] = r.randomized ? rng.uniform(2.2, 4.0) : 2.8;
  k["cutter_slowdown"] = r.randomized ? rng.uniform(0, 8) : 5;
  k["density"] = r.randomized ? rng.uniform(0.5, 1.6) : 1.0;
  k["has_cut_in"] = r.randomized ? (rng.chance(0.7) ? 1 : 0) : 1;

  Simulation sim;
  sim.paths.push_back(
      PathBuilder(0, 0, 0, 2.0).straight(450).arc(1500, k["curve"]).straight(1100).build());
  const Path& road = sim.paths[0];
  Ids ids;
  const double v_ego = k["ego_speed"];
  const double ego_s = 300;
  Vehicle ego = make_ego(0, ego_s, lane_w, v_ego, v_ego + 1);
  if (r.randomized) {
    ego.lanes = lanes;
    ego.auto_lane_change = rng.chance(0.3);
  }
  sim.vehicles.push_back(ego);

  // The cutter starts behind in the left lane and gains (closing speed × cut_in_time) metres.
  const double closing = 6.0;
  const double cutter_v = v_ego + closing;
  const double cutter_s = ego_s + k["cut_in_gap"] + 4.6 - closing * (k["cut_in_time"] + kWarmup);
  if (k["has_cut_in"] > 0.5) {
    Vehicle cutter = make_vehicle(rng, ids, AgentClass::Car, 0, cutter_s, 2 * lane_w, cutter_v);
    cutter.v = cutter_v;
    cutter.idm.T = 0.9;
    cutter.lane_change_events.push_back({k["cut_in_time"], lane_w, k["cut_in_duration"]});
    cutter.speed_events.push_back(
        {k["cut_in_time"] + k["cut_in_duration"], v_ego - k["cutter_slowdown"]});
    cutter.speed_events.push_back({k["cut_in_time"] + k["cut_in_duration"] + 5, v_ego + 1});
    sim.vehicles.push_back(cutter);
  }
  const double density = k["density"];
  const double span_from = -800, span_to = road.length() - 50;
  populate_lane(sim, rng, ids,
                {0,
                 0.0,
                 span_from,
                 span_to,
                 22 / density,
                 55 / density,
                 v_ego - 3,
                 1.0,
                 0.3,
                 {},
                 lanes,
                 0.3});
  populate_lane(sim, rng, ids,
                {0,
                 lane_w,
                 span_from,
                 span_to,
                 30 / density,
                 65 / density,
                 v_ego + 0.5,
                 1.0,
                 0.05,
                 {{ego_s - 45, ego_s + 70}},
                 lanes,
                 0.3});
  populate_lane(sim, rng, ids,
                {0,
                 2 * lane_w,
                 span_from,
                 span_to,
                 35 / density,
                 75 / density,
                 v_ego + 5,
                 1.5,
                 0.0,
                 {{cutter_s - 50, cutter_s + 70}, {ego_s - 10, ego_s + 60}},
                 lanes,
                 0.3});

  MapBuilder map;
  const auto lane_ids = add_one_way_road(map, road, lanes, lane_w, 0, road.length(), 30.0);
  map.route({lane_ids[1]});
  RecordingSpec spec;
  spec.name = r.name;
  spec.description = r.description;
  if (r.randomized)
    add_corpus_clutter(sim, rng, ids,
                       {.s_from = ego_s - 50,
                        .s_to = ego_s + 500,
                        .right_kerb = -lane_w / 2,
                        .left_kerb = 2.5 * lane_w},
                       spec, k);
  spec.provenance = provenance("highway_cut_in", r.seed, r.randomized, k);
  return record_scene(sim, spec, map.take(), map.take_graph());
}

}  // namespace gw::gen
