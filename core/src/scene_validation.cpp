#include "gw/scene_validation.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "gw/load_error.hpp"

namespace gw {

namespace {

std::string idx(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

void check_size(const BoxSize& s, const std::string& file, const std::string& field) {
  if (!(s.length > 0 && s.width > 0 && s.height >= 0) || s.length > 100 || s.width > 100) {
    throw LoadError(file, field, "expected length and width in (0, 100] m and height >= 0");
  }
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void check_bound(double v, double bound, const char* what, const std::string& file,
                 const std::string& field) {
  if (!(std::fabs(v) <= bound)) {
    throw LoadError(
        file, field,
        std::string("expected ") + what + " within +-" + number(bound) + ", found " + number(v));
  }
}

void check_point(double x, double y, const std::string& file, const std::string& field) {
  check_bound(x, kMaxSceneCoordinate, "a coordinate (m)", file, field + ".x");
  check_bound(y, kMaxSceneCoordinate, "a coordinate (m)", file, field + ".y");
}

void check_pose(const Pose& p, const std::string& file, const std::string& field) {
  check_point(p.x, p.y, file, field);
  check_bound(p.yaw, 100.0, "a heading (rad)", file, field + ".yaw");
}

void check_velocity(double vx, double vy, const std::string& file, const std::string& field) {
  check_bound(vx, kMaxSceneSpeed, "a speed (m/s)", file, field + ".vx");
  check_bound(vy, kMaxSceneSpeed, "a speed (m/s)", file, field + ".vy");
}

void check_future(const std::vector<Pose>& future, int steps, const std::string& file,
                  const std::string& field) {
  if (future.size() > static_cast<std::size_t>(steps)) {
    throw LoadError(file, field,
                    "has " + std::to_string(future.size()) +
                        " poses, more than future_steps = " + std::to_string(steps));
  }
  for (std::size_t i = 0; i < future.size(); ++i) check_pose(future[i], file, idx(field, i));
}

// Each signal names a stop line or lane centreline of the map, or a lane of the lane graph, at most
// once per frame.
void check_signals(const std::map<std::int64_t, MapElementType>& map_types,
                   const std::set<std::int64_t>& lane_ids, const Frame& f, const std::string& file,
                   const std::string& frame_field) {
  std::set<std::int64_t> seen;
  for (std::size_t i = 0; i < f.signals.size(); ++i) {
    const Signal& sig = f.signals[i];
    const std::string field = idx(frame_field + ".signals", i) + ".map_id";
    const auto it = map_types.find(sig.map_id);
    if (it == map_types.end() && lane_ids.count(sig.map_id)) {
      if (!seen.insert(sig.map_id).second)
        throw LoadError(file, field,
                        "lane " + std::to_string(sig.map_id) + " has two signals in this frame");
      continue;
    }
    if (it == map_types.end())
      throw LoadError(file, field, "no map element or lane has id " + std::to_string(sig.map_id));
    if (it->second != MapElementType::StopLine && it->second != MapElementType::LaneCenterline) {
      throw LoadError(file, field,
                      "map element " + std::to_string(sig.map_id) + " is a " +
                          std::string(to_string(it->second)) +
                          "; a signal controls a stop_line or lane_centerline");
    }
    if (!seen.insert(sig.map_id).second) {
      throw LoadError(
          file, field,
          "map element " + std::to_string(sig.map_id) + " has two signals in this frame");
    }
  }
}

void check_points(const std::vector<Point2>& pts, std::size_t at_least, const char* what,
                  const std::string& file, const std::string& field) {
  for (std::size_t k = 0; k < pts.size(); ++k) check_point(pts[k].x, pts[k].y, file, idx(field, k));
  if (pts.size() < at_least) {
    throw LoadError(file, field,
                    "expected at least " + std::to_string(at_least) + " points for " + what +
                        ", found " + std::to_string(pts.size()));
  }
}

// Version 2's map: areas and lanes with unique ids, every lane a lane refers to (successor,
// predecessor, neighbour, the route) present, and no lane id that is also a map element's (a
// signal names either).
std::set<std::int64_t> check_lane_graph(const Scene& s,
                                        const std::map<std::int64_t, MapElementType>& map_types,
                                        const std::string& file) {
  std::set<std::int64_t> area_ids;
  for (std::size_t i = 0; i < s.drivable_area.size(); ++i) {
    const DrivableArea& a = s.drivable_area[i];
    const std::string field = idx("drivable_area", i);
    if (!area_ids.insert(a.id).second)
      throw LoadError(file, field + ".id", "duplicate drivable area id " + std::to_string(a.id));
    check_points(a.polygon, 3, "a polygon", file, field + ".polygon");
  }
  std::set<std::int64_t> lane_ids;
  for (std::size_t i = 0; i < s.lanes.size(); ++i) {
    const Lane& l = s.lanes[i];
    const std::string field = idx("lanes", i);
    if (!lane_ids.insert(l.id).second)
      throw LoadError(file, field + ".id", "duplicate lane id " + std::to_string(l.id));
    if (map_types.count(l.id)) {
      throw LoadError(file, field + ".id",
                      "lane id " + std::to_string(l.id) + " is also a map element's");
    }
    check_points(l.centerline, 2, "a centerline", file, field + ".centerline");
    check_points(l.left_boundary, 0, "a boundary", file, field + ".left_boundary");
    check_points(l.right_boundary, 0, "a boundary", file, field + ".right_boundary");
    if (!l.polygon.empty()) check_points(l.polygon, 3, "a polygon", file, field + ".polygon");
    if (l.left_boundary.size() == 1 || l.right_boundary.size() == 1) {
      throw LoadError(file, field, "a boundary needs at least 2 points");
    }
    if (l.speed_limit && !(*l.speed_limit > 0 && *l.speed_limit <= kMaxSceneSpeed)) {
      throw LoadError(file, field + ".speed_limit",
                      "expected a speed limit in (0, " + number(kMaxSceneSpeed) + "] m/s, found " +
                          number(*l.speed_limit));
    }
  }
  const auto check_ref = [&](std::int64_t id, const std::string& field) {
    if (!lane_ids.count(id)) throw LoadError(file, field, "no lane has id " + std::to_string(id));
  };
  for (std::size_t i = 0; i < s.lanes.size(); ++i) {
    const Lane& l = s.lanes[i];
    const std::string field = idx("lanes", i);
    for (std::size_t k = 0; k < l.successors.size(); ++k)
      check_ref(l.successors[k], idx(field + ".successors", k));
    for (std::size_t k = 0; k < l.predecessors.size(); ++k)
      check_ref(l.predecessors[k], idx(field + ".predecessors", k));
    if (l.left) check_ref(l.left->id, field + ".left_neighbour.id");
    if (l.right) check_ref(l.right->id, field + ".right_neighbour.id");
  }
  for (std::size_t k = 0; k < s.route.size(); ++k) check_ref(s.route[k], idx("route", k));
  return lane_ids;
}

}  // namespace

void validate_scene(const Scene& s, const std::string& file) {
  if (s.name.empty()) throw LoadError(file, "name", "must not be empty");
  if (s.name.size() > kMaxSceneNameBytes) {
    throw LoadError(file, "name",
                    "expected at most " + std::to_string(kMaxSceneNameBytes) + " bytes, found " +
                        std::to_string(s.name.size()));
  }
  if (!(s.period > 0 && s.period <= 10)) {
    throw LoadError(file, "period", "expected seconds between frames in (0, 10]");
  }
  if (s.future_steps < 1 || s.future_steps > 200) {
    throw LoadError(file, "future_steps", "expected an integer in [1, 200]");
  }
  check_size(s.ego_size, file, "ego_size");
  if (s.frames.empty()) throw LoadError(file, "frames", "expected at least one frame");

  std::map<std::int64_t, MapElementType> map_types;
  for (std::size_t i = 0; i < s.map.size(); ++i) {
    const auto& m = s.map[i];
    const std::string field = idx("map", i);
    if (!map_types.emplace(m.id, m.type).second) {
      throw LoadError(file, field + ".id", "duplicate map element id " + std::to_string(m.id));
    }
    for (std::size_t k = 0; k < m.points.size(); ++k) {
      check_point(m.points[k].x, m.points[k].y, file, idx(field + ".points", k));
    }
    const std::size_t min_points = m.type == MapElementType::Crosswalk ? 3 : 2;
    if (m.points.size() < min_points) {
      throw LoadError(file, field + ".points",
                      "expected at least " + std::to_string(min_points) + " points for a " +
                          std::string(to_string(m.type)) + ", found " +
                          std::to_string(m.points.size()));
    }
  }

  const std::set<std::int64_t> lane_ids = check_lane_graph(s, map_types, file);

  for (std::size_t fi = 0; fi < s.frames.size(); ++fi) {
    const Frame& f = s.frames[fi];
    const std::string field = idx("frames", fi);
    if (fi > 0) {
      const double dt = f.timestamp - s.frames[fi - 1].timestamp;
      if (!(dt > 0)) {
        throw LoadError(file, field + ".timestamp",
                        "timestamps must increase: " + std::to_string(f.timestamp) + " after " +
                            std::to_string(s.frames[fi - 1].timestamp));
      }
      if (std::fabs(dt - s.period) > 0.1 * s.period) {
        throw LoadError(file, field + ".timestamp",
                        "expected one period (" + std::to_string(s.period) +
                            " s) after the previous frame, found " + std::to_string(dt) + " s");
      }
    }
    check_bound(f.timestamp, kMaxSceneTimestamp, "a timestamp (s)", file, field + ".timestamp");
    check_pose(f.ego.pose, file, field + ".ego.pose");
    check_velocity(f.ego.vx, f.ego.vy, file, field + ".ego");
    check_bound(f.ego.ax, kMaxSceneAcceleration, "an acceleration (m/s2)", file, field + ".ego.ax");
    check_bound(f.ego.ay, kMaxSceneAcceleration, "an acceleration (m/s2)", file, field + ".ego.ay");
    check_future(f.ego.future, s.future_steps, file, field + ".ego.future");
    std::set<std::int64_t> ids;
    for (std::size_t ai = 0; ai < f.agents.size(); ++ai) {
      const AgentState& a = f.agents[ai];
      const std::string af = idx(field + ".agents", ai);
      if (!ids.insert(a.id).second) {
        throw LoadError(
            file, af + ".id",
            "duplicate track id " + std::to_string(a.id) + " in frame " + std::to_string(fi));
      }
      check_size(a.size, file, af + ".size");
      check_pose(a.pose, file, af + ".pose");
      check_velocity(a.vx, a.vy, file, af);
      if (a.score && !(*a.score >= 0 && *a.score <= 1)) {
        throw LoadError(file, af + ".score", "expected a detection score in [0, 1]");
      }
      check_future(a.future, s.future_steps, file, af + ".future");
    }
    check_signals(map_types, lane_ids, f, file, field);
  }
}

namespace {

struct TensorName {
  std::size_t frame;
  std::string kind;
};

std::optional<TensorName> split_frame_tensor_name(const std::string& name) {
  constexpr std::string_view prefix = "frames.";
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  const char* begin = name.data() + prefix.size();
  const char* end = name.data() + name.size();
  std::size_t frame = 0;
  auto [ptr, ec] = std::from_chars(begin, end, frame);
  if (ec != std::errc() || ptr == begin || ptr == end || *ptr != '.') return std::nullopt;
  return TensorName{frame, std::string(ptr + 1, end)};
}

// Dimensions shared by all frames, fixed the first time each is seen.
class SharedDims {
 public:
  SharedDims(const std::string& file) : file_(file) {}
  void bind(const std::string& dim, std::int64_t value, const TensorView& t) {
    auto [it, inserted] = dims_.emplace(dim, std::make_pair(value, t.name));
    if (!inserted && it->second.first != value) {
      throw LoadError(file_, "tensor '" + t.name + "'",
                      "shape " + t.shape_string() + " has " + dim + " = " + std::to_string(value) +
                          " but tensor '" + it->second.second + "' has " + dim + " = " +
                          std::to_string(it->second.first));
    }
  }

 private:
  std::string file_;
  std::map<std::string, std::pair<std::int64_t, std::string>> dims_;
};

struct ShapeRule {
  std::string_view kind;
  std::vector<std::string_view> dims;  // "N" is the frame's agent count, others shared
};

const std::vector<ShapeRule>& shape_rules() {
  using namespace tensor_names;
  static const std::vector<ShapeRule> rules = {
      {kInstanceFeatures, {"N", "C"}},
      {kMotionQueries, {"N", "M", "C"}},
      {kPlanningQueries, {"M_ego", "C"}},
      {kEgoFeature, {"C"}},
      {kMapEmbedding, {"P", "C"}},
      {kRecordedPlan, {"M_ego", "T", "2"}},
      {kRecordedPlanConfidence, {"M_ego"}},
      {kRecordedAttention, {"M_ego", "N"}},
      {kRecordedAlpha, {"N", "M"}},
      {kRecordedNeighbours, {"K"}},
      {kRecordedAttentionHeads, {"H", "M_ego", "K"}},
      {kRecordedWorldState, {"S_w", "N+1", "C_w"}},
      {kRecordedMotions, {"N", "M", "T_m", "2"}},
      {kRecordedMotionConfidence, {"N", "M"}},
  };
  return rules;
}

// recorded.neighbours holds agent rows of the frame, each at most once, or -1 for a padded slot.
void check_neighbour_rows(const TensorView& t, std::int64_t n_agents, const std::string& file) {
  std::set<std::int64_t> seen;
  for (std::size_t k = 0; k < t.numel(); ++k) {
    const float v = t.at(k);
    const bool whole = v == std::floor(v);
    if (!whole || v < -1 || v >= static_cast<float>(n_agents) ||
        (v >= 0 && !seen.insert(static_cast<std::int64_t>(v)).second)) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", static_cast<double>(v));
      throw LoadError(file, "tensor '" + t.name + "'",
                      "slot " + std::to_string(k) + " is " + value +
                          ": expected a distinct agent row in [0, " + std::to_string(n_agents) +
                          ") or -1 for padding");
    }
  }
}

std::string expected_shape(const ShapeRule& rule) {
  std::string s = "[";
  for (std::size_t i = 0; i < rule.dims.size(); ++i) {
    if (i) s += ", ";
    s += rule.dims[i];
  }
  return s + "]";
}

}  // namespace

void validate_scene_tensors(const Scene& s, const SafeTensorsFile& tensors) {
  const std::string& file = tensors.path();
  SharedDims shared(file);
  for (const TensorView& t : tensors.tensors()) {
    const std::string field = "tensor '" + t.name + "'";
    if (t.name.rfind("extra.", 0) == 0) continue;
    auto parsed = split_frame_tensor_name(t.name);
    if (!parsed) {
      throw LoadError(file, field,
                      "unknown tensor name (expected frames.<index>.<name> or extra.<name>)");
    }
    if (parsed->frame >= s.frames.size()) {
      throw LoadError(file, field,
                      "frame index " + std::to_string(parsed->frame) + " but the scene has " +
                          std::to_string(s.frames.size()) + " frames");
    }
    const ShapeRule* rule = nullptr;
    for (const auto& r : shape_rules()) {
      if (r.kind == parsed->kind) rule = &r;
    }
    if (!rule) {
      throw LoadError(file, field,
                      "unknown per-frame tensor '" + parsed->kind +
                          "' (see docs/scene-format.md for the names)");
    }
    if (t.shape.size() != rule->dims.size()) {
      throw LoadError(file, field,
                      "expected shape " + expected_shape(*rule) + ", found " + t.shape_string());
    }
    const auto n_agents = static_cast<std::int64_t>(s.frames[parsed->frame].agents.size());
    for (std::size_t d = 0; d < rule->dims.size(); ++d) {
      const std::string_view dim = rule->dims[d];
      if (dim == "N" || dim == "N+1") {
        if (t.shape[d] != n_agents + (dim == "N+1")) {
          throw LoadError(file, field,
                          "expected shape " + expected_shape(*rule) +
                              " with N = " + std::to_string(n_agents) + " agents of frame " +
                              std::to_string(parsed->frame) + ", found " + t.shape_string());
        }
      } else if (dim == "2") {
        if (t.shape[d] != 2) {
          throw LoadError(
              file, field,
              "expected shape " + expected_shape(*rule) + ", found " + t.shape_string());
        }
      } else {
        if (t.shape[d] == 0 && dim != "P") {
          throw LoadError(file, field,
                          std::string(dim) + " must be positive, found " + t.shape_string());
        }
        shared.bind(std::string(dim), t.shape[d], t);
      }
    }
    if (auto bad = t.first_non_finite()) {
      throw LoadError(file, field,
                      "element " + std::to_string(*bad) + " is " +
                          (std::isnan(t.at(*bad)) ? "NaN" : "infinite"));
    }
    if (parsed->kind == tensor_names::kRecordedNeighbours) check_neighbour_rows(t, n_agents, file);
    // Confidences are probabilities; recorded trajectories stay within the coordinate bound.
    const bool confidence = parsed->kind == tensor_names::kRecordedPlanConfidence ||
                            parsed->kind == tensor_names::kRecordedMotionConfidence;
    const bool metres = parsed->kind == tensor_names::kRecordedPlan ||
                        parsed->kind == tensor_names::kRecordedMotions;
    if (confidence || metres) {
      for (std::size_t k = 0; k < t.numel(); ++k) {
        const double v = t.at(k);
        if (confidence ? !(v >= 0 && v <= 1) : std::abs(v) > kMaxSceneCoordinate) {
          char value[32];
          std::snprintf(value, sizeof value, "%g", v);
          throw LoadError(file, field,
                          "element " + std::to_string(k) + " is " + value +
                              (confidence ? ": expected a confidence in [0, 1]"
                                          : ": beyond the scene coordinate bound (1e7 m)"));
        }
      }
    }
    if (parsed->kind == tensor_names::kRecordedWorldState && t.shape[0] < 2) {
      throw LoadError(file, field,
                      "expected S + 1 >= 2 solver states (W_cur and at least one step), found " +
                          t.shape_string());
    }
  }
}

}  // namespace gw
