#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gw/input_file.hpp"
#include "gw/json_input.hpp"
#include "gw/load_error.hpp"
#include "gw/output_file.hpp"
#include "gw/scene_io.hpp"
#include "gw/scene_validation.hpp"
#include "json_fields.hpp"

namespace gw {

namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;
using json_fields::Reader;

constexpr const char* kFormatTag = "gwscene";

Pose parse_pose(const Reader& r, const json& v, const std::string& path) {
  auto a = r.numbers<3>(v, path, "a pose [x, y, yaw]");
  return {a[0], a[1], a[2]};
}

std::vector<Pose> parse_future(const Reader& r, const json& v, const std::string& path) {
  r.array(v, path);
  std::vector<Pose> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(parse_pose(r, v[i], Reader::index(path, i)));
  return out;
}

AgentState parse_agent(const Reader& r, const json& v, const std::string& path) {
  AgentState a;
  a.id = r.integer(r.member(v, "id", path), Reader::join(path, "id"));
  const std::string cls = r.string(r.member(v, "class", path), Reader::join(path, "class"));
  auto c = parse_agent_class(cls);
  if (!c) {
    r.fail(Reader::join(path, "class"),
           "unknown class '" + cls +
               "' (expected car, truck, bus, trailer, construction_vehicle, bicycle, motorcycle, "
               "pedestrian, barrier, traffic_cone or other)");
  }
  a.cls = *c;
  auto s = r.numbers<3>(r.member(v, "size", path), Reader::join(path, "size"),
                        "a size [length, width, height]");
  a.size = {s[0], s[1], s[2]};
  a.pose = parse_pose(r, r.member(v, "pose", path), Reader::join(path, "pose"));
  auto vel = r.numbers<2>(r.member(v, "velocity", path), Reader::join(path, "velocity"),
                          "a velocity [vx, vy]");
  a.vx = vel[0];
  a.vy = vel[1];
  if (const json* score = r.optional_member(v, "score")) {
    a.score = r.number(*score, Reader::join(path, "score"));
  }
  a.future = parse_future(r, r.member(v, "future", path), Reader::join(path, "future"));
  return a;
}

Frame parse_frame(const Reader& r, const json& v, const std::string& path) {
  Frame f;
  f.timestamp = r.number(r.member(v, "timestamp", path), Reader::join(path, "timestamp"));
  const std::string cmd = r.string(r.member(v, "command", path), Reader::join(path, "command"));
  auto c = parse_command(cmd);
  if (!c)
    r.fail(Reader::join(path, "command"),
           "unknown command '" + cmd + "' (expected left, straight or right)");
  f.command = *c;
  const std::string ego_path = Reader::join(path, "ego");
  const json& ego = r.member(v, "ego", path);
  f.ego.pose = parse_pose(r, r.member(ego, "pose", ego_path), Reader::join(ego_path, "pose"));
  auto vel = r.numbers<2>(r.member(ego, "velocity", ego_path), Reader::join(ego_path, "velocity"),
                          "a velocity [vx, vy]");
  auto acc = r.numbers<2>(r.member(ego, "acceleration", ego_path),
                          Reader::join(ego_path, "acceleration"), "an acceleration [ax, ay]");
  f.ego.vx = vel[0];
  f.ego.vy = vel[1];
  f.ego.ax = acc[0];
  f.ego.ay = acc[1];
  f.ego.future =
      parse_future(r, r.member(ego, "future", ego_path), Reader::join(ego_path, "future"));
  const std::string agents_path = Reader::join(path, "agents");
  const json& agents = r.array(r.member(v, "agents", path), agents_path);
  f.agents.reserve(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    f.agents.push_back(parse_agent(r, agents[i], Reader::index(agents_path, i)));
  }
  if (const json* signals = r.optional_member(v, "signals")) {
    const std::string signals_path = Reader::join(path, "signals");
    const json& list = r.array(*signals, signals_path);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string sp = Reader::index(signals_path, i);
      Signal sig;
      sig.map_id = r.integer(r.member(list[i], "map_id", sp), Reader::join(sp, "map_id"));
      const std::string state = r.string(r.member(list[i], "state", sp), Reader::join(sp, "state"));
      const auto st = parse_signal_state(state);
      if (!st) {
        r.fail(Reader::join(sp, "state"),
               "unknown signal state '" + state + "' (expected red, yellow, green or unknown)");
      }
      sig.state = *st;
      f.signals.push_back(sig);
    }
  }
  return f;
}

MapElement parse_map_element(const Reader& r, const json& v, const std::string& path) {
  MapElement m;
  m.id = r.integer(r.member(v, "id", path), Reader::join(path, "id"));
  const std::string type = r.string(r.member(v, "type", path), Reader::join(path, "type"));
  auto t = parse_map_element_type(type);
  if (!t) {
    r.fail(Reader::join(path, "type"),
           "unknown map element type '" + type +
               "' (expected lane_centerline, lane_divider, road_boundary, crosswalk or stop_line)");
  }
  m.type = *t;
  const std::string pts_path = Reader::join(path, "points");
  const json& pts = r.array(r.member(v, "points", path), pts_path);
  m.points.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    auto p = r.numbers<2>(pts[i], Reader::index(pts_path, i), "a point [x, y]");
    m.points.push_back({p[0], p[1]});
  }
  return m;
}

std::vector<Point2> parse_points(const Reader& r, const json& v, const std::string& path) {
  const json& pts = r.array(v, path);
  std::vector<Point2> out;
  out.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    auto p = r.numbers<2>(pts[i], Reader::index(path, i), "a point [x, y]");
    out.push_back({p[0], p[1]});
  }
  return out;
}

std::vector<std::int64_t> parse_ids(const Reader& r, const json& v, const std::string& path) {
  const json& list = r.array(v, path);
  std::vector<std::int64_t> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i)
    out.push_back(r.integer(list[i], Reader::index(path, i)));
  return out;
}

bool parse_bool(const Reader& r, const json& v, const std::string& path) {
  if (!v.is_boolean()) r.fail(path, "expected true or false, found " + json_fields::type_of(v));
  return v.get<bool>();
}

DrivableArea parse_area(const Reader& r, const json& v, const std::string& path) {
  DrivableArea a;
  a.id = r.integer(r.member(v, "id", path), Reader::join(path, "id"));
  const std::string kind = r.string(r.member(v, "kind", path), Reader::join(path, "kind"));
  const auto k = parse_area_kind(kind);
  if (!k) {
    r.fail(Reader::join(path, "kind"),
           "unknown kind '" + kind + "' (expected road, intersection or car_park)");
  }
  a.kind = *k;
  a.polygon = parse_points(r, r.member(v, "polygon", path), Reader::join(path, "polygon"));
  return a;
}

std::optional<LaneNeighbour> parse_neighbour(const Reader& r, const json& v,
                                             const std::string& path) {
  if (v.is_null()) return std::nullopt;
  LaneNeighbour n;
  n.id = r.integer(r.member(v, "id", path), Reader::join(path, "id"));
  n.same_direction =
      parse_bool(r, r.member(v, "same_direction", path), Reader::join(path, "same_direction"));
  return n;
}

Lane parse_lane(const Reader& r, const json& v, const std::string& path) {
  Lane l;
  l.id = r.integer(r.member(v, "id", path), Reader::join(path, "id"));
  l.centerline = parse_points(r, r.member(v, "centerline", path), Reader::join(path, "centerline"));
  const auto points = [&](const char* key, std::vector<Point2>& out) {
    if (const json* x = r.optional_member(v, key))
      out = parse_points(r, *x, Reader::join(path, key));
  };
  points("left_boundary", l.left_boundary);
  points("right_boundary", l.right_boundary);
  points("polygon", l.polygon);
  if (const json* x = r.optional_member(v, "successors"))
    l.successors = parse_ids(r, *x, Reader::join(path, "successors"));
  if (const json* x = r.optional_member(v, "predecessors"))
    l.predecessors = parse_ids(r, *x, Reader::join(path, "predecessors"));
  if (const json* x = r.optional_member(v, "left_neighbour"))
    l.left = parse_neighbour(r, *x, Reader::join(path, "left_neighbour"));
  if (const json* x = r.optional_member(v, "right_neighbour"))
    l.right = parse_neighbour(r, *x, Reader::join(path, "right_neighbour"));
  if (const json* x = r.optional_member(v, "intersection"))
    l.intersection = parse_bool(r, *x, Reader::join(path, "intersection"));
  if (const json* x = r.optional_member(v, "speed_limit"); x && !x->is_null())
    l.speed_limit = r.number(*x, Reader::join(path, "speed_limit"));
  return l;
}

// ---- writing ------------------------------------------------------------------------------

ojson points_json(const std::vector<Point2>& pts) {
  ojson out = ojson::array();
  for (const auto& p : pts) out.push_back(ojson::array({p.x, p.y}));
  return out;
}

ojson neighbour_json(const std::optional<LaneNeighbour>& n) {
  if (!n) return nullptr;
  return {{"id", n->id}, {"same_direction", n->same_direction}};
}

ojson lane_json(const Lane& l) {
  ojson j = ojson::object();
  j["id"] = l.id;
  j["centerline"] = points_json(l.centerline);
  if (!l.left_boundary.empty()) j["left_boundary"] = points_json(l.left_boundary);
  if (!l.right_boundary.empty()) j["right_boundary"] = points_json(l.right_boundary);
  if (!l.polygon.empty()) j["polygon"] = points_json(l.polygon);
  j["successors"] = l.successors;
  j["predecessors"] = l.predecessors;
  j["left_neighbour"] = neighbour_json(l.left);
  j["right_neighbour"] = neighbour_json(l.right);
  j["intersection"] = l.intersection;
  j["speed_limit"] = l.speed_limit ? ojson(*l.speed_limit) : ojson(nullptr);
  return j;
}

ojson pose_json(const Pose& p) {
  return ojson::array({p.x, p.y, p.yaw});
}

ojson future_json(const std::vector<Pose>& f) {
  ojson a = ojson::array();
  for (const auto& p : f) a.push_back(pose_json(p));
  return a;
}

bool contains_object(const ojson& v) {
  if (v.is_object()) {
    for (const auto& x : v) {
      if (x.is_object() || contains_object(x)) return true;
    }
    return false;
  }
  if (v.is_array()) {
    for (const auto& x : v) {
      if (x.is_object() || contains_object(x)) return true;
    }
  }
  return false;
}

// Values without nested objects go on one line; everything else is indented.
void print(std::ostringstream& out, const ojson& v, int indent) {
  if (!contains_object(v) || v.empty()) {
    out << v.dump(-1, ' ', false, ojson::error_handler_t::replace);
    return;
  }
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const std::string close(static_cast<std::size_t>(indent), ' ');
  if (v.is_object()) {
    out << "{\n";
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!first) out << ",\n";
      first = false;
      out << pad << ojson(it.key()).dump(-1, ' ', false, ojson::error_handler_t::replace) << ": ";
      print(out, it.value(), indent + 2);
    }
    out << "\n" << close << "}";
  } else {
    out << "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out << ",\n";
      out << pad;
      print(out, v[i], indent + 2);
    }
    out << "\n" << close << "]";
  }
}

}  // namespace

std::string tensors_path_for(const std::string& json_path) {
  const std::string suffix = ".json";
  std::string base = json_path;
  if (base.size() >= suffix.size() &&
      base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
    base.resize(base.size() - suffix.size());
  }
  return base + ".safetensors";
}

Scene parse_scene_json(std::string_view text, const std::string& file) {
  const json root = parse_json_input(text, file);
  Reader r(file);
  Scene s;
  try {
    if (!root.is_object()) r.fail("", "expected a JSON object at the top level");
    const std::string format = r.string(r.member(root, "format", ""), "format");
    if (format != kFormatTag) r.fail("format", "expected \"gwscene\", found \"" + format + "\"");
    s.version = static_cast<int>(r.integer(r.member(root, "version", ""), "version"));
    if (s.version < kOldestSceneFormatVersion || s.version > kSceneFormatVersion) {
      r.fail("version", "unsupported version " + std::to_string(s.version) +
                            " (this build reads versions " +
                            std::to_string(kOldestSceneFormatVersion) + " to " +
                            std::to_string(kSceneFormatVersion) + ")");
    }
    s.name = r.string(r.member(root, "name", ""), "name");
    if (const json* d = r.optional_member(root, "description"))
      s.description = r.string(*d, "description");
    if (const json* src = r.optional_member(root, "source")) s.source = r.string(*src, "source");
    if (const json* p = r.optional_member(root, "provenance")) {
      if (!p->is_object())
        r.fail("provenance", "expected an object, found " + json_fields::type_of(*p));
      s.provenance = p->dump();
    }
    s.period = r.number(r.member(root, "period", ""), "period");
    s.future_steps =
        static_cast<int>(r.integer(r.member(root, "future_steps", ""), "future_steps"));
    auto es =
        r.numbers<3>(r.member(root, "ego_size", ""), "ego_size", "a size [length, width, height]");
    s.ego_size = {es[0], es[1], es[2]};
    const json& map = r.array(r.member(root, "map", ""), "map");
    s.map.reserve(map.size());
    for (std::size_t i = 0; i < map.size(); ++i)
      s.map.push_back(parse_map_element(r, map[i], Reader::index("map", i)));
    // Version 2's map: optional, absent from version 1 files.
    if (const json* d = r.optional_member(root, "drivable_area")) {
      const json& list = r.array(*d, "drivable_area");
      for (std::size_t i = 0; i < list.size(); ++i)
        s.drivable_area.push_back(parse_area(r, list[i], Reader::index("drivable_area", i)));
    }
    if (const json* l = r.optional_member(root, "lanes")) {
      const json& list = r.array(*l, "lanes");
      for (std::size_t i = 0; i < list.size(); ++i)
        s.lanes.push_back(parse_lane(r, list[i], Reader::index("lanes", i)));
    }
    if (const json* route = r.optional_member(root, "route"))
      s.route = parse_ids(r, *route, "route");
    if (s.version < 2 && (!s.drivable_area.empty() || !s.lanes.empty() || !s.route.empty())) {
      r.fail("version", "version 1 has no drivable_area, lanes or route (write version 2)");
    }
    const json& frames = r.array(r.member(root, "frames", ""), "frames");
    s.frames.reserve(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i)
      s.frames.push_back(parse_frame(r, frames[i], Reader::index("frames", i)));
    validate_scene(s, file);
    if (const json* t = r.optional_member(root, "tensors")) {
      const std::string name = r.string(*t, "tensors");
      if (name.empty() || name.find('/') != std::string::npos) {
        r.fail("tensors", "expected a file name beside the scene, found \"" + name + "\"");
      }
      const auto dir = std::filesystem::path(file).parent_path();
      const std::string tpath = (dir / name).string();
      auto tensors = std::make_shared<SafeTensorsFile>(SafeTensorsFile::open(tpath));
      validate_scene_tensors(s, *tensors);
      s.tensors = std::move(tensors);
    }
  } catch (const json::exception& e) {
    throw LoadError(file, "", std::string("malformed JSON content: ") + e.what());
  }
  s.json_path = file;
  return s;
}

Scene load_scene(const std::string& json_path) {
  return reading_file(json_path, [&] {
    const auto file = FileBytes::read(json_path, kMaxJsonFileBytes);
    return parse_scene_json(file->text(), json_path);
  });
}

std::string scene_to_json(const Scene& s, const std::string& tensors_file) {
  ojson root = ojson::object();
  root["format"] = kFormatTag;
  // The version the content needs: a scene with version 2's map says 2.
  const bool v2 = !s.drivable_area.empty() || !s.lanes.empty() || !s.route.empty();
  root["version"] = v2 ? std::max(s.version, 2) : s.version;
  root["name"] = s.name;
  root["description"] = s.description;
  root["source"] = s.source;
  if (!s.provenance.empty()) {
    root["provenance"] = parse_ordered_json_input(s.provenance, s.name, "provenance");
  }
  root["period"] = s.period;
  root["future_steps"] = s.future_steps;
  root["ego_size"] = ojson::array({s.ego_size.length, s.ego_size.width, s.ego_size.height});
  root["tensors"] = tensors_file.empty() ? ojson(nullptr) : ojson(tensors_file);
  ojson map = ojson::array();
  for (const auto& m : s.map) {
    ojson pts = ojson::array();
    for (const auto& p : m.points) pts.push_back(ojson::array({p.x, p.y}));
    map.push_back({{"id", m.id}, {"type", to_string(m.type)}, {"points", std::move(pts)}});
  }
  root["map"] = std::move(map);
  if (!s.drivable_area.empty()) {
    ojson areas = ojson::array();
    for (const DrivableArea& a : s.drivable_area)
      areas.push_back(
          {{"id", a.id}, {"kind", to_string(a.kind)}, {"polygon", points_json(a.polygon)}});
    root["drivable_area"] = std::move(areas);
  }
  if (!s.lanes.empty()) {
    ojson lanes = ojson::array();
    for (const Lane& l : s.lanes) lanes.push_back(lane_json(l));
    root["lanes"] = std::move(lanes);
  }
  if (!s.route.empty()) root["route"] = s.route;
  ojson frames = ojson::array();
  for (const auto& f : s.frames) {
    ojson agents = ojson::array();
    for (const auto& a : f.agents) {
      ojson aj = ojson::object();
      aj["id"] = a.id;
      aj["class"] = to_string(a.cls);
      aj["size"] = ojson::array({a.size.length, a.size.width, a.size.height});
      aj["pose"] = pose_json(a.pose);
      aj["velocity"] = ojson::array({a.vx, a.vy});
      if (a.score) aj["score"] = *a.score;
      aj["future"] = future_json(a.future);
      agents.push_back(std::move(aj));
    }
    ojson ego = ojson::object();
    ego["pose"] = pose_json(f.ego.pose);
    ego["velocity"] = ojson::array({f.ego.vx, f.ego.vy});
    ego["acceleration"] = ojson::array({f.ego.ax, f.ego.ay});
    ego["future"] = future_json(f.ego.future);
    ojson fj = ojson::object();
    fj["timestamp"] = f.timestamp;
    fj["command"] = to_string(f.command);
    fj["ego"] = std::move(ego);
    fj["agents"] = std::move(agents);
    if (!f.signals.empty()) {
      ojson signals = ojson::array();
      for (const Signal& sig : f.signals)
        signals.push_back({{"map_id", sig.map_id}, {"state", to_string(sig.state)}});
      fj["signals"] = std::move(signals);
    }
    frames.push_back(std::move(fj));
  }
  root["frames"] = std::move(frames);
  std::ostringstream out;
  print(out, root, 0);
  out << "\n";
  return out.str();
}

void save_scene(const Scene& scene, const std::string& json_path,
                const SafeTensorsWriter* tensors) {
  validate_scene(scene, json_path);
  std::string tensors_file;
  if (tensors && !tensors->empty()) {
    // Checked against the frames before anything replaces an existing file.
    const std::string tpath = tensors_path_for(json_path);
    const std::string bytes = tensors->bytes();
    validate_scene_tensors(scene, SafeTensorsFile::parse(FileBytes::of(tpath, bytes)));
    write_file_atomically(tpath, bytes);
    tensors_file = std::filesystem::path(tpath).filename().string();
  }
  write_file_atomically(json_path, scene_to_json(scene, tensors_file));
}

}  // namespace gw
