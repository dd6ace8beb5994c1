#include "clutter.hpp"

#include <algorithm>
#include <utility>

#include "quantize.hpp"

namespace gw::gen {

namespace {

struct Kerb {
  double lateral;
  double outward;  // +1: the kerb is on the left of the path, -1: on the right
};

std::vector<Kerb> kerbs_of(const RoadsideSite& site) {
  std::vector<Kerb> out;
  if (!std::isnan(site.right_kerb)) out.push_back({site.right_kerb, -1});
  if (!std::isnan(site.left_kerb)) out.push_back({site.left_kerb, +1});
  return out;
}

// Cars parked nose to tail just beyond the kerb, as in a parking bay.
void add_parked_row(Simulation& sim, Rng& rng, Ids& ids, int path, Kerb kerb, double s0,
                    double length) {
  for (double s = s0; s < s0 + length;) {
    Vehicle v = make_parked(rng, ids, path, 0, 0);
    v.s = s + v.size.length / 2;
    v.d = kerb.lateral + kerb.outward * (v.size.width / 2 + 0.4);
    s += v.size.length + rng.uniform(0.6, 3.0);
    if (rng.chance(0.85)) sim.vehicles.push_back(std::move(v));
  }
}

// Cones on the edge line (just clear of the lane's traffic), barriers behind them and now and
// then a construction vehicle standing in the works.
void add_works_zone(Simulation& sim, Rng& rng, Ids& ids, int path, Kerb kerb, double s0,
                    double length) {
  const double cone_step = rng.uniform(3, 5);
  for (double s = s0; s < s0 + length; s += cone_step)
    sim.vehicles.push_back(make_static_object(ids.take(), AgentClass::TrafficCone, {0.4, 0.4, 0.7},
                                              path, s, kerb.lateral - kerb.outward * 0.15));
  for (double s = s0 + 4; s < s0 + length - 4; s += rng.uniform(6, 10))
    sim.vehicles.push_back(make_static_object(ids.take(), AgentClass::Barrier, {2.0, 0.5, 1.0},
                                              path, s, kerb.lateral + kerb.outward * 0.9));
  if (rng.chance(0.5)) {
    sim.vehicles.push_back(
        make_static_object(ids.take(), AgentClass::ConstructionVehicle, {7.0, 2.5, 3.0}, path,
                           s0 + length * rng.uniform(0.3, 0.7), kerb.lateral + kerb.outward * 3.0));
  }
}

// Someone walking along the pavement behind the kerb, either way.
void add_pavement_walker(Simulation& sim, Rng& rng, Ids& ids, int path, Kerb kerb, double s_from,
                         double s_to) {
  const Path& p = sim.paths[static_cast<std::size_t>(path)];
  const double d = kerb.lateral + kerb.outward * rng.uniform(1.5, 4.0);
  const double s0 = rng.uniform(s_from, s_to);
  std::vector<Point2> route = p.offset_points(d, s0, s0 + rng.uniform(30, 80), 2.0);
  if (rng.chance(0.5)) std::reverse(route.begin(), route.end());
  sim.pedestrians.push_back(
      make_pedestrian(rng, ids, std::move(route), -1, 0, rng.uniform(0.9, 1.6)));
}

}  // namespace

void add_roadside_clutter(Simulation& sim, Rng& rng, Ids& ids, const RoadsideSite& site,
                          std::map<std::string, double>& knobs) {
  const std::vector<Kerb> kerbs = kerbs_of(site);
  if (kerbs.empty()) return;
  auto pick_kerb = [&] {
    return kerbs[static_cast<std::size_t>(rng.integer(0, static_cast<int>(kerbs.size()) - 1))];
  };
  const double span = site.s_to - site.s_from;
  knobs["clutter_parked_rows"] = 0;
  if (site.parked_rows) {
    const int rows = rng.chance(0.5) ? rng.integer(1, 3) : 0;
    for (int i = 0; i < rows; ++i) {
      const double length = rng.uniform(20, 60);
      add_parked_row(sim, rng, ids, site.path, pick_kerb(), site.s_from + rng.uniform(0, span),
                     length);
    }
    knobs["clutter_parked_rows"] = rows;
  }
  knobs["clutter_works_zone"] = 0;
  if (site.works_zone && rng.chance(0.4)) {
    const double length = rng.uniform(25, 80);
    add_works_zone(sim, rng, ids, site.path, pick_kerb(),
                   site.s_from + rng.uniform(0, std::max(0.0, span - length)), length);
    knobs["clutter_works_zone"] = length;
  }
  knobs["clutter_pavement_pedestrians"] = 0;
  if (site.pavement && rng.chance(0.6)) {
    const int count = rng.integer(8, 30);
    for (int i = 0; i < count; ++i)
      add_pavement_walker(sim, rng, ids, site.path, pick_kerb(), site.s_from, site.s_to);
    knobs["clutter_pavement_pedestrians"] = count;
  }
}

void draw_detection_noise(Rng& rng, RecordingSpec& spec, std::map<std::string, double>& knobs) {
  knobs["detection_jitter_m"] = 0;
  knobs["false_positives_per_frame"] = 0;
  if (rng.chance(1.0 / 3.0)) return;
  DetectionNoise n;
  n.position_sd = quantize(rng.uniform(0.05, 0.35), 1e-3);
  n.yaw_sd = quantize(rng.uniform(0.01, 0.06), 1e-4);
  n.velocity_sd = quantize(rng.uniform(0.1, 0.5), 1e-3);
  n.false_positives_per_frame = quantize(rng.uniform(0, 2.5), 1e-3);
  n.seed = rng.next();
  knobs["detection_jitter_m"] = n.position_sd;
  knobs["false_positives_per_frame"] = n.false_positives_per_frame;
  spec.detections = n;
}

void add_corpus_clutter(Simulation& sim, Rng& rng, Ids& ids, const RoadsideSite& site,
                        RecordingSpec& spec, std::map<std::string, double>& knobs) {
  add_roadside_clutter(sim, rng, ids, site, knobs);
  draw_detection_noise(rng, spec, knobs);
}

}  // namespace gw::gen
