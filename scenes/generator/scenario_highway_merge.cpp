#include <cmath>

#include "clutter.hpp"
#include "scenarios.hpp"

namespace gw::gen {

// The ego joins a busy two-lane road from an on-ramp and has to find a gap in the right lane;
// main-road drivers make room by zipping or moving over.
Scene build_highway_merge(const ScenarioRequest& r) {
  Rng rng(r.seed);
  const double lane_w = 3.6;
  const std::vector<double> lanes = {0.0, lane_w};
  std::map<std::string, double> k;
  k["main_speed"] = r.randomized ? rng.uniform(14, 26) : 20;
  k["right_lane_gap"] = r.randomized ? rng.uniform(12, 40) : 20;
  k["ramp_angle"] = r.randomized ? rng.uniform(0.15, 0.4) : 0.3;
  k["ego_start"] = r.randomized ? rng.uniform(0, 60) : 20;

  Simulation sim;
  const double main_x0 = -400, merge_x = 200;
  sim.paths.push_back(PathBuilder(main_x0, 0, 0, 2.0).straight(1700).build());
  const double a = k["ramp_angle"];
  PathBuilder ramp(merge_x - 260, -260 * std::tan(a) * 0.55, a, 1.0);
  ramp.straight(70).blend_to(merge_x, 0, 0).straight(1100 - merge_x);
  sim.paths.push_back(ramp.build());
  const Path& main = sim.paths[0];
  const Path& rp = sim.paths[1];
  const double s_merge_main = merge_x - main_x0;
  const double s_merge_ramp = rp.project({merge_x, 0}, 0, rp.length())->s;

  Ids ids;
  Vehicle ego = make_ego(1, k["ego_start"], 0, 15, k["main_speed"] + 2);
  ego.merges.push_back({0, 0.0, s_merge_ramp, s_merge_main, 140});
  sim.vehicles.push_back(ego);

  const double v = k["main_speed"];
  const std::size_t first_main = sim.vehicles.size();
  populate_lane(sim, rng, ids,
                {0,
                 0.0,
                 -700,
                 main.length() - 50,
                 k["right_lane_gap"] * 0.6,
                 k["right_lane_gap"] * 1.4,
                 v,
                 1.2,
                 0.15,
                 {},
                 lanes,
                 0.6});
  populate_lane(sim, rng, ids,
                {0, lane_w, -700, main.length() - 50, 35, 70, v + 4, 1.5, 0.05, {}, lanes, 0.5});
  for (std::size_t i = first_main; i < sim.vehicles.size(); ++i) {
    sim.vehicles[i].merges.push_back({1, 0.0, s_merge_main, s_merge_ramp, 140});
  }
  // Occasional ramp traffic behind the ego.
  Vehicle ramp_follower = make_vehicle(rng, ids, AgentClass::Car, 1, k["ego_start"] - 35, 0, v);
  ramp_follower.merges.push_back({0, 0.0, s_merge_ramp, s_merge_main, 140});
  sim.vehicles.push_back(ramp_follower);

  MapBuilder map;
  // The main road's right edge opens where the ramp joins.
  for (double d : lanes) map.centerline(main, d, 0, main.length());
  map.divider(main, lane_w / 2, 0, main.length());
  map.boundary(main, lane_w * 1.5, 0, main.length());
  map.boundary(main, -lane_w / 2, 0, s_merge_main - 110);
  map.boundary(main, -lane_w / 2, s_merge_main + 40, main.length());
  map.centerline(rp, 0, 0, s_merge_ramp);
  map.boundary(rp, lane_w / 2, 0, s_merge_ramp - 45);
  map.boundary(rp, -lane_w / 2, 0, s_merge_ramp + 40);
  // The lane graph: the ramp joins the right lane where its centerline meets it.
  constexpr double kLimit = 27.8;
  const auto right_before = map.lane(main, 0, 0, s_merge_main, lane_w, kLimit);
  const auto right_after = map.lane(main, 0, s_merge_main, main.length(), lane_w, kLimit);
  const auto left = map.lane(main, lane_w, 0, main.length(), lane_w, kLimit);
  const auto ramp_lane = map.lane(rp, 0, 0, s_merge_ramp, lane_w, 22.2);
  map.connect(right_before, right_after);
  map.connect(ramp_lane, right_after);
  map.beside(left, right_before);
  map.beside(left, right_after);
  map.road_area(main, -lane_w / 2, 1.5 * lane_w, 0, main.length());
  map.road_area(rp, -lane_w / 2, lane_w / 2, 0, s_merge_ramp + 40);
  map.route({ramp_lane, right_after});
  RecordingSpec spec;
  spec.name = r.name;
  spec.description = r.description;
  if (r.randomized)
    add_corpus_clutter(sim, rng, ids,
                       {.s_from = s_merge_main - 280 + k["ego_start"],
                        .s_to = s_merge_main + 400,
                        .left_kerb = 1.5 * lane_w,
                        .parked_rows = false},
                       spec, k);
  spec.provenance = provenance("highway_merge", r.seed, r.randomized, k);
  return record_scene(sim, spec, map.take(), map.take_graph());
}

}  // namespace gw::gen
