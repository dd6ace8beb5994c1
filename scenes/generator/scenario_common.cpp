#include "scenario_common.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace gw::gen {

BoxSize sample_size(AgentClass cls, Rng& rng) {
  switch (cls) {
    case AgentClass::Truck:
      return {rng.uniform(6.5, 10.0), rng.uniform(2.4, 2.6), rng.uniform(3.0, 3.8)};
    case AgentClass::Bus:
      return {rng.uniform(11.0, 12.5), 2.55, rng.uniform(3.1, 3.4)};
    case AgentClass::Motorcycle:
      return {rng.uniform(2.0, 2.3), rng.uniform(0.7, 0.9), 1.4};
    case AgentClass::Bicycle:
      return {rng.uniform(1.7, 1.9), rng.uniform(0.55, 0.7), 1.7};
    case AgentClass::Pedestrian:
      return {rng.uniform(0.5, 0.8), rng.uniform(0.5, 0.8), rng.uniform(1.5, 1.9)};
    case AgentClass::Barrier:
      return {rng.uniform(1.5, 2.5), 0.5, 1.0};
    case AgentClass::TrafficCone:
      return {0.4, 0.4, 0.7};
    default:
      return {rng.uniform(4.1, 5.0), rng.uniform(1.75, 2.0), rng.uniform(1.45, 1.75)};
  }
}

AgentClass sample_vehicle_class(Rng& rng, double truck_share) {
  const double u = rng.uniform();
  if (u < truck_share) return AgentClass::Truck;
  if (u < truck_share * 1.3) return AgentClass::Bus;
  if (u < truck_share * 1.3 + 0.05) return AgentClass::Motorcycle;
  return AgentClass::Car;
}

Vehicle make_vehicle(Rng& rng, Ids& ids, AgentClass cls, int path, double s, double d, double v0) {
  Vehicle v;
  v.id = ids.take();
  v.cls = cls;
  v.size = sample_size(cls, rng);
  v.path = path;
  v.s = s;
  v.d = d;
  v.idm.v0 = v0;
  v.idm.T = rng.uniform(1.0, 1.7);
  v.idm.a = cls == AgentClass::Truck || cls == AgentClass::Bus ? rng.uniform(0.8, 1.2)
                                                               : rng.uniform(1.2, 2.0);
  v.idm.b = rng.uniform(1.8, 2.6);
  v.idm.s0 = rng.uniform(1.8, 2.5);
  v.v = v0 * rng.uniform(0.85, 1.0);
  return v;
}

Vehicle make_ego(int path, double s, double d, double v, double v0) {
  Vehicle e;
  e.id = kEgoId;
  e.ego = true;
  e.cls = AgentClass::Car;
  e.size = {4.084, 1.85, 1.56};
  e.path = path;
  e.s = s;
  e.d = d;
  e.v = v;
  e.idm = Idm{v0, 1.4, 1.6, 2.2, 2.2};
  return e;
}

Vehicle make_static_object(std::int64_t id, AgentClass cls, BoxSize size, int path, double s,
                           double d) {
  Vehicle v;
  v.id = id;
  v.cls = cls;
  v.size = size;
  v.path = path;
  v.s = s;
  v.d = d;
  v.parked = true;
  v.idm.v0 = 0;
  return v;
}

Vehicle make_parked(Rng& rng, Ids& ids, int path, double s, double d) {
  const std::int64_t id = ids.take();
  const AgentClass cls = rng.chance(0.9) ? AgentClass::Car : AgentClass::Truck;
  const BoxSize size =
      cls == AgentClass::Car ? sample_size(AgentClass::Car, rng) : BoxSize{6.0, 2.2, 2.6};
  return make_static_object(id, cls, size, path, s, d);
}

void populate_lane(Simulation& sim, Rng& rng, Ids& ids, const LanePopulation& spec) {
  double s = spec.s_to;
  while (s > spec.s_from) {
    const AgentClass cls = sample_vehicle_class(rng, spec.truck_share);
    const double v0 = std::max(3.0, rng.normal(spec.v0_mean, spec.v0_sd));
    Vehicle v = make_vehicle(rng, ids, cls, spec.path, s, spec.lateral, v0);
    bool clear = true;
    for (const auto& [a, b] : spec.keep_clear) {
      if (s + v.size.length / 2 > a && s - v.size.length / 2 < b) clear = false;
    }
    if (clear) {
      if (spec.lanes.size() >= 2 && rng.chance(spec.lane_change_share)) {
        v.lanes = spec.lanes;
        v.auto_lane_change = true;
        v.next_decision = rng.uniform(0.0, 1.0);
      }
      s -= v.size.length;
      sim.vehicles.push_back(std::move(v));
    } else {
      s -= 2.0;
      continue;
    }
    s -= rng.uniform(spec.gap_min, spec.gap_max);
  }
}

Pedestrian make_pedestrian(Rng& rng, Ids& ids, std::vector<Point2> route, double curb_distance,
                           double start_time, double speed) {
  Pedestrian p;
  p.id = ids.take();
  p.size = sample_size(AgentClass::Pedestrian, rng);
  // Dense samples keep the heading blend at a corner within half a metre of it.
  std::vector<Point2> dense;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const double len = std::hypot(route[i + 1].x - route[i].x, route[i + 1].y - route[i].y);
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.5)));
    for (int k = 0; k < n; ++k) {
      const double u = static_cast<double>(k) / n;
      dense.push_back({route[i].x + u * (route[i + 1].x - route[i].x),
                       route[i].y + u * (route[i + 1].y - route[i].y)});
    }
  }
  dense.push_back(route.back());
  p.path = Path(std::move(dense));
  p.s_curb = curb_distance;
  p.start_time = start_time;
  p.speed = speed;
  return p;
}

std::optional<std::pair<double, double>> first_crossing(const Path& a, const Path& b) {
  const auto& pa = a.points();
  const auto& pb = b.points();
  double sa = 0;
  for (std::size_t i = 0; i + 1 < pa.size(); ++i) {
    const double ax = pa[i + 1].x - pa[i].x, ay = pa[i + 1].y - pa[i].y;
    const double la = std::hypot(ax, ay);
    double sb = 0;
    for (std::size_t j = 0; j + 1 < pb.size(); ++j) {
      const double bx = pb[j + 1].x - pb[j].x, by = pb[j + 1].y - pb[j].y;
      const double lb = std::hypot(bx, by);
      const double den = ax * by - ay * bx;
      if (std::fabs(den) > 1e-12) {
        const double dx = pb[j].x - pa[i].x, dy = pb[j].y - pa[i].y;
        const double u = (dx * by - dy * bx) / den;
        const double w = (dx * ay - dy * ax) / den;
        if (u >= 0 && u <= 1 && w >= 0 && w <= 1) return std::make_pair(sa + u * la, sb + w * lb);
      }
      sb += lb;
    }
    sa += la;
  }
  return std::nullopt;
}

Path reversed_offset(const Path& p, double lateral) {
  std::vector<Point2> pts = p.offset_points(lateral, 0, p.length(), 1.0);
  std::reverse(pts.begin(), pts.end());
  return Path(std::move(pts));
}

std::vector<std::int64_t> add_one_way_road(MapBuilder& map, const Path& p,
                                           const std::vector<double>& lanes, double lane_width,
                                           double s0, double s1, double speed_limit) {
  for (double d : lanes) map.centerline(p, d, s0, s1);
  for (std::size_t i = 0; i + 1 < lanes.size(); ++i)
    map.divider(p, 0.5 * (lanes[i] + lanes[i + 1]), s0, s1);
  map.boundary(p, lanes.front() - lane_width / 2, s0, s1);
  map.boundary(p, lanes.back() + lane_width / 2, s0, s1);
  std::vector<std::int64_t> ids;
  for (double d : lanes) ids.push_back(map.lane(p, d, s0, s1, lane_width, speed_limit));
  for (std::size_t i = 0; i + 1 < ids.size(); ++i) map.beside(ids[i + 1], ids[i]);
  map.road_area(p, lanes.front() - lane_width / 2, lanes.back() + lane_width / 2, s0, s1);
  return ids;
}

std::string provenance(const std::string& kind, std::uint64_t seed, bool randomized,
                       const std::map<std::string, double>& knobs) {
  nlohmann::json j;  // sorted keys, as the reader re-serialises them
  j["generator"] = "gwdebug scenario generator 1";
  j["kind"] = kind;
  j["seed"] = seed;
  j["randomized"] = randomized;
  nlohmann::json k = nlohmann::json::object();
  for (const auto& [name, value] : knobs) k[name] = std::round(value * 1000) / 1000;
  j["knobs"] = k;
  return j.dump();
}

}  // namespace gw::gen
