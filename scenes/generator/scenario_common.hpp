#pragma once

// Building blocks shared by the scenario builders: vehicle and pedestrian factories, lane
// population, path utilities and provenance text.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "map_builder.hpp"
#include "path.hpp"
#include "recorder.hpp"
#include "rng.hpp"
#include "traffic.hpp"

namespace gw::gen {

inline constexpr std::int64_t kEgoId = 1;

class Ids {
 public:
  std::int64_t take() { return next_++; }

 private:
  std::int64_t next_ = 2;
};

BoxSize sample_size(AgentClass cls, Rng& rng);
AgentClass sample_vehicle_class(Rng& rng, double truck_share);

Vehicle make_vehicle(Rng& rng, Ids& ids, AgentClass cls, int path, double s, double d, double v0);
Vehicle make_ego(int path, double s, double d, double v, double v0);
// A vehicle or object that stands still where it is put (the traffic drives around or past it).
Vehicle make_static_object(std::int64_t id, AgentClass cls, BoxSize size, int path, double s,
                           double d);
Vehicle make_parked(Rng& rng, Ids& ids, int path, double s, double d);

struct LanePopulation {
  int path = 0;
  double lateral = 0;
  double s_from = 0, s_to = 0;
  double gap_min = 30, gap_max = 60;  // bumper-to-bumper spacing, m
  double v0_mean = 13, v0_sd = 1;
  double truck_share = 0.1;
  std::vector<std::pair<double, double>> keep_clear;  // s ranges left empty
  std::vector<double> lanes;                          // enables lane changes when 2+
  double lane_change_share = 0.0;                     // fraction that may change lanes
};
void populate_lane(Simulation& sim, Rng& rng, Ids& ids, const LanePopulation& spec);

Pedestrian make_pedestrian(Rng& rng, Ids& ids, std::vector<Point2> route, double curb_distance,
                           double start_time, double speed);

// First crossing of two paths, as arc lengths (on a, on b).
std::optional<std::pair<double, double>> first_crossing(const Path& a, const Path& b);
// The same road run the other way, offset to the left by `lateral` (e.g. the oncoming lane).
Path reversed_offset(const Path& p, double lateral);

// The road's lanes, dividers and edges for lanes of one direction at `lanes` offsets (rightmost
// first), its lane graph and its surface; returns the lanes' ids in the same order.
std::vector<std::int64_t> add_one_way_road(MapBuilder& map, const Path& p,
                                           const std::vector<double>& lanes, double lane_width,
                                           double s0, double s1, double speed_limit);

std::string provenance(const std::string& kind, std::uint64_t seed, bool randomized,
                       const std::map<std::string, double>& knobs);

struct ScenarioRequest {
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  bool randomized = false;  // corpus scenes sample their knobs; built-in scenes use fixed ones
};

}  // namespace gw::gen
