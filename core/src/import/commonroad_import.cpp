#include "gw/import/commonroad_import.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "gw/driving_command.hpp"
#include "gw/input_file.hpp"
#include "gw/load_error.hpp"
#include "gw/scene_validation.hpp"
#include "import/commonroad_road.hpp"

namespace gw::import {

namespace {

constexpr double kMaxTimeStep = 1e7;

using tinyxml2::XMLElement;

struct State {
  double x = 0, y = 0, yaw = 0, v = 0;
};

struct Obstacle {
  std::int64_t id = 0;
  std::string type;
  double length = 0, width = 0;
  std::map<long, State> states;  // by time step
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw LoadError(file_, field, what);
  }

  const XMLElement* child(const XMLElement* e, const char* name, const std::string& field) const {
    const XMLElement* c = e->FirstChildElement(name);
    if (!c) fail(field + "." + name, "missing");
    return c;
  }

  double number(const XMLElement* e, const std::string& field) const {
    const char* text = e->GetText();
    if (!text) fail(field, "expected a number, found nothing");
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    while (end && (*end == ' ' || *end == '\n' || *end == '\t' || *end == '\r')) ++end;
    if (end == text || (end && *end != '\0') || !std::isfinite(v))
      fail(field, std::string("expected a number, found '") + text + "'");
    return v;
  }

  // <name><exact>v</exact></name>, or the middle of <intervalStart>/<intervalEnd>.
  double value(const XMLElement* parent, const char* name, const std::string& field) const {
    const XMLElement* e = child(parent, name, field);
    const std::string f = field + "." + name;
    if (const XMLElement* x = e->FirstChildElement("exact")) return number(x, f + ".exact");
    const XMLElement* lo = e->FirstChildElement("intervalStart");
    const XMLElement* hi = e->FirstChildElement("intervalEnd");
    if (lo && hi) return 0.5 * (number(lo, f + ".intervalStart") + number(hi, f + ".intervalEnd"));
    if (e->GetText()) return number(e, f);
    fail(f, "expected <exact> or <intervalStart>/<intervalEnd>");
  }

  Point2 point(const XMLElement* p, const std::string& field) const {
    return {number(child(p, "x", field), field + ".x"), number(child(p, "y", field), field + ".y")};
  }

  State state(const XMLElement* s, const std::string& field, long& step) const {
    State st;
    const XMLElement* pos = child(s, "position", field);
    const XMLElement* pt = pos->FirstChildElement("point");
    if (!pt)
      fail(field + ".position", "expected a <point> (shapes as positions are not supported)");
    const Point2 p = point(pt, field + ".position.point");
    st.x = p.x;
    st.y = p.y;
    st.yaw = value(s, "orientation", field);
    st.v = s->FirstChildElement("velocity") ? value(s, "velocity", field) : 0.0;
    const double t = value(s, "time", field);
    // A recording has at most a few thousand steps; 1e7 keeps the step arithmetic exact.
    if (!(t >= 0 && t <= kMaxTimeStep) || std::abs(t - std::round(t)) > 1e-6) {
      fail(field + ".time",
           "expected a whole time step in [0, 1e7], found " + printable(std::to_string(t), 40));
    }
    step = std::lround(t);
    return st;
  }

  std::vector<Point2> bound(const XMLElement* lanelet, const char* name,
                            const std::string& field) const {
    const XMLElement* b = child(lanelet, name, field);
    std::vector<Point2> pts;
    int i = 0;
    for (const XMLElement* p = b->FirstChildElement("point"); p;
         p = p->NextSiblingElement("point"), ++i) {
      pts.push_back(point(p, field + "." + name + ".point[" + std::to_string(i) + "]"));
    }
    if (pts.size() < 2)
      fail(field + "." + name, "expected at least 2 points, found " + std::to_string(pts.size()));
    return pts;
  }

  std::int64_t id(const XMLElement* e, const std::string& field) const {
    const char* text = e->Attribute("id");
    char* end = nullptr;
    errno = 0;
    const long long v = text ? std::strtoll(text, &end, 10) : 0;
    if (!text || end == text || *end != '\0') fail(field + ".id", "expected an integer attribute");
    // strtoll clamps out-of-range ids to the same value: distinct ids would become duplicates.
    if (errno == ERANGE) {
      fail(field + ".id",
           "expected an integer id of at most 19 digits, found " + printable(text, 40));
    }
    return v;
  }

 private:
  std::string file_;
};

std::optional<AgentClass> class_for(const std::string& type) {
  static const std::map<std::string, AgentClass> table = {{"car", AgentClass::Car},
                                                          {"truck", AgentClass::Truck},
                                                          {"bus", AgentClass::Bus},
                                                          {"bicycle", AgentClass::Bicycle},
                                                          {"pedestrian", AgentClass::Pedestrian},
                                                          {"motorcycle", AgentClass::Motorcycle},
                                                          {"priorityVehicle", AgentClass::Car},
                                                          {"parkedVehicle", AgentClass::Car},
                                                          {"taxi", AgentClass::Car},
                                                          {"train", AgentClass::Other},
                                                          {"unknown", AgentClass::Other}};
  const auto it = table.find(type);
  if (it == table.end()) return std::nullopt;
  return it->second;
}

std::vector<Point2> resample(const std::vector<Point2>& pts, std::size_t n) {
  std::vector<double> cum{0.0};
  for (std::size_t i = 1; i < pts.size(); ++i)
    cum.push_back(cum.back() + std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y));
  std::vector<Point2> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double target = n > 1 ? cum.back() * static_cast<double>(i) / (n - 1) : 0.0;
    std::size_t j =
        static_cast<std::size_t>(std::upper_bound(cum.begin(), cum.end(), target) - cum.begin());
    j = std::clamp<std::size_t>(j, 1, pts.size() - 1);
    const double len = cum[j] - cum[j - 1];
    const double u = len > 0 ? (target - cum[j - 1]) / len : 0.0;
    out.push_back({pts[j - 1].x + u * (pts[j].x - pts[j - 1].x),
                   pts[j - 1].y + u * (pts[j].y - pts[j - 1].y)});
  }
  return out;
}

std::vector<Point2> centre_line(const std::vector<Point2>& left, const std::vector<Point2>& right) {
  const std::size_t n = std::max(left.size(), right.size());
  const auto l = left.size() == n ? left : resample(left, n);
  const auto r = right.size() == n ? right : resample(right, n);
  std::vector<Point2> c;
  for (std::size_t i = 0; i < n; ++i)
    c.push_back({0.5 * (l[i].x + r[i].x), 0.5 * (l[i].y + r[i].y)});
  return c;
}

// The same line in either direction gives the same key (centimetres).
std::string line_key(std::vector<Point2> pts) {
  auto cm = [](double v) { return std::llround(v * 100); };
  if (std::make_pair(cm(pts.back().x), cm(pts.back().y)) <
      std::make_pair(cm(pts.front().x), cm(pts.front().y)))
    std::reverse(pts.begin(), pts.end());
  std::string key;
  for (const Point2& p : pts) key += std::to_string(cm(p.x)) + "," + std::to_string(cm(p.y)) + ";";
  return key;
}

std::string join_counts(const std::map<std::string, int>& counts) {
  std::string s;
  for (const auto& [what, n] : counts)
    s += (s.empty() ? "" : ", ") + what + " " + std::to_string(n);
  return s.empty() ? "none" : s;
}

// The obstacles' recorded tracks: 2020a <dynamicObstacle>/<staticObstacle>, 2018b
// <obstacle><role>. Static ones are counted in `dropped`.
std::vector<Obstacle> read_obstacles(const Reader& rd, const XMLElement* root,
                                     std::map<std::string, int>& dropped) {
  std::vector<Obstacle> obstacles;
  int index = 0;
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement(), ++index) {
    const std::string tag = e->Name();
    bool dynamic = tag == "dynamicObstacle";
    if (tag == "obstacle") {
      const XMLElement* role = e->FirstChildElement("role");
      dynamic = role && role->GetText() && std::string(role->GetText()) == "dynamic";
      if (!dynamic) {
        ++dropped["static obstacles"];
        continue;
      }
    } else if (tag == "staticObstacle" || tag == "environmentObstacle") {
      ++dropped["static obstacles"];
      continue;
    }
    if (!dynamic) continue;
    Obstacle ob;
    ob.id = rd.id(e, tag);
    const std::string field = tag + "[id=" + std::to_string(ob.id) + "]";
    const XMLElement* type = rd.child(e, "type", field);
    ob.type = type->GetText() ? type->GetText() : "";
    const XMLElement* shape = rd.child(e, "shape", field);
    if (const XMLElement* rect = shape->FirstChildElement("rectangle")) {
      ob.length = rd.number(rd.child(rect, "length", field + ".shape.rectangle"),
                            field + ".shape.rectangle.length");
      ob.width = rd.number(rd.child(rect, "width", field + ".shape.rectangle"),
                           field + ".shape.rectangle.width");
    } else if (const XMLElement* circle = shape->FirstChildElement("circle")) {
      ob.length = ob.width = 2 * rd.number(rd.child(circle, "radius", field + ".shape.circle"),
                                           field + ".shape.circle.radius");
    } else {
      ++dropped["obstacles with a shape other than rectangle or circle"];
      continue;
    }
    if (!(ob.length > 0 && ob.width > 0)) rd.fail(field + ".shape", "expected a positive size");
    long step = 0;
    const State init = rd.state(rd.child(e, "initialState", field), field + ".initialState", step);
    ob.states[step] = init;
    if (const XMLElement* traj = e->FirstChildElement("trajectory")) {
      int i = 0;
      for (const XMLElement* s = traj->FirstChildElement("state"); s;
           s = s->NextSiblingElement("state"), ++i) {
        const State st = rd.state(s, field + ".trajectory.state[" + std::to_string(i) + "]", step);
        ob.states[step] = st;
      }
    }
    obstacles.push_back(std::move(ob));
  }
  return obstacles;
}

struct EgoTrack {
  std::map<long, State> track;
  std::string source;  // where it came from, for the report
  BoxSize size{4.084, 1.85, 1.56};
  bool size_known = false;
};

// The ego: the planning problem's initial state, and a recorded track when there is one (that
// obstacle leaves `obstacles`).
EgoTrack choose_ego(const Reader& rd, const XMLElement* root, const CommonRoadOptions& o,
                    std::vector<Obstacle>& obstacles) {
  const XMLElement* problem = root->FirstChildElement("planningProblem");
  EgoTrack ego;
  std::optional<std::int64_t> ego_obstacle = o.ego_obstacle;
  if (!ego_obstacle) {
    if (!problem) rd.fail("planningProblem", "missing (and no ego obstacle chosen)");
    long step = 0;
    const State init = rd.state(rd.child(problem, "initialState", "planningProblem"),
                                "planningProblem.initialState", step);
    ego.track[step] = init;
    ego.source = "planning problem " + std::to_string(rd.id(problem, "planningProblem"));
    for (const Obstacle& ob : obstacles) {
      const auto it = ob.states.find(step);
      if (it == ob.states.end()) continue;
      const double d = std::hypot(it->second.x - init.x, it->second.y - init.y);
      const double dyaw = std::remainder(it->second.yaw - init.yaw, 2 * M_PI);
      if (d < 0.5 && std::abs(dyaw) < 0.1) ego_obstacle = ob.id;
    }
  }
  if (ego_obstacle) {
    const auto it = std::find_if(obstacles.begin(), obstacles.end(),
                                 [&](const Obstacle& ob) { return ob.id == *ego_obstacle; });
    if (it == obstacles.end())
      rd.fail("--ego", "no dynamic obstacle with id " + std::to_string(*ego_obstacle));
    ego.track = it->states;
    ego.size = {it->length, it->width, 1.56};
    ego.size_known = true;
    ego.source += (ego.source.empty() ? "" : ", ") + std::string("recorded track of obstacle ") +
                  std::to_string(it->id);
    obstacles.erase(it);
  }
  return ego;
}

// The scene's frames every `stride` steps of the ego track, with the obstacles of a known class
// present in at least one of them (counted per class in the report).
void add_frames(Scene& scene, const EgoTrack& ego, const std::vector<Obstacle>& obstacles,
                long stride, double dt, const CommonRoadOptions& o,
                std::map<std::string, int>& dropped, std::map<std::string, int>& per_class,
                std::set<std::int64_t>& used) {
  const std::map<long, State>& ego_track = ego.track;
  const long t0 = ego_track.begin()->first;
  std::vector<long> steps;
  for (long s = t0; ego_track.count(s); s += stride) steps.push_back(s);

  auto pose_of = [](const State& s) { return Pose{s.x, s.y, s.yaw}; };
  auto future_of = [&](const std::map<long, State>& track, std::size_t k) {
    std::vector<Pose> f;
    for (int j = 1; j <= o.future_steps; ++j) {
      const auto it = track.find(steps[k] + j * stride);
      if (it == track.end()) break;
      f.push_back(pose_of(it->second));
    }
    return f;
  };

  for (const Obstacle& ob : obstacles) {
    const auto cls = class_for(ob.type);
    if (!cls) {
      ++dropped["obstacles of type " + (ob.type.empty() ? std::string("?") : ob.type)];
      continue;
    }
    bool present = false;
    for (long s : steps) present = present || ob.states.count(s);
    if (!present) {
      ++dropped["obstacles not present at any frame"];
      continue;
    }
    ++per_class[std::string(to_string(*cls))];
    used.insert(ob.id);
  }
  for (std::size_t k = 0; k < steps.size(); ++k) {
    Frame f;
    f.timestamp = static_cast<double>(steps[k] - t0) * dt;
    const State& e = ego_track.at(steps[k]);
    f.ego.pose = pose_of(e);
    f.ego.vx = e.v * std::cos(e.yaw);
    f.ego.vy = e.v * std::sin(e.yaw);
    if (k > 0) {
      const State& p = ego_track.at(steps[k - 1]);
      f.ego.ax = (f.ego.vx - p.v * std::cos(p.yaw)) / o.period;
      f.ego.ay = (f.ego.vy - p.v * std::sin(p.yaw)) / o.period;
    }
    f.ego.future = future_of(ego_track, k);
    f.command = derive_command(f.ego.pose, f.ego.future);
    for (const Obstacle& ob : obstacles) {
      if (!used.count(ob.id)) continue;
      const auto it = ob.states.find(steps[k]);
      if (it == ob.states.end()) continue;
      AgentState a;
      a.id = ob.id;
      a.cls = *class_for(ob.type);
      a.size = {ob.length, ob.width, a.cls == AgentClass::Pedestrian ? 1.75 : 1.5};
      a.pose = pose_of(it->second);
      a.vx = it->second.v * std::cos(it->second.yaw);
      a.vy = it->second.v * std::sin(it->second.yaw);
      a.future = future_of(ob.states, k);
      f.agents.push_back(std::move(a));
    }
    scene.frames.push_back(std::move(f));
  }
}

// The map elements each traffic light controls (by light id): the stop line of every lanelet that
// refers to the light, or its centre line where it has none.
using ControlledElements = std::map<std::int64_t, std::vector<std::int64_t>>;

// Lanelets: centre-line, and each bound once (a boundary where no lanelet is adjacent); returns
// how many lanelets there were.
// The integer `ref` attribute of every <name> child of e.
std::vector<std::int64_t> refs_of(const Reader& rd, const XMLElement* e, const char* name,
                                  const std::string& field) {
  std::vector<std::int64_t> refs;
  for (const XMLElement* r = e ? e->FirstChildElement(name) : nullptr; r;
       r = r->NextSiblingElement(name)) {
    const char* text = r->Attribute("ref");
    char* end = nullptr;
    errno = 0;
    const long long v = text ? std::strtoll(text, &end, 10) : 0;
    if (!text || end == text || *end != '\0' || errno == ERANGE)
      rd.fail(field + "." + name + ".ref", "expected an integer attribute");
    refs.push_back(v);
  }
  return refs;
}

// Speed limits by traffic sign id: the elements of a speed-limit sign (Germany's 274, the US's
// R2-1), their value in m/s as CommonRoad 2020a stores it.
std::map<std::int64_t, double> speed_limit_signs(const Reader& rd, const XMLElement* root) {
  std::map<std::int64_t, double> out;
  for (const XMLElement* sign = root->FirstChildElement("trafficSign"); sign;
       sign = sign->NextSiblingElement("trafficSign")) {
    const std::int64_t id = rd.id(sign, "trafficSign");
    const std::string field = "trafficSign[id=" + std::to_string(id) + "]";
    for (const XMLElement* el = sign->FirstChildElement("trafficSignElement"); el;
         el = el->NextSiblingElement("trafficSignElement")) {
      const XMLElement* code = el->FirstChildElement("trafficSignID");
      const std::string c = code && code->GetText() ? code->GetText() : "";
      if (c != "274" && c != "R2-1") continue;
      const XMLElement* value = el->FirstChildElement("additionalValue");
      if (!value) continue;
      const double v = rd.number(value, field + ".trafficSignElement.additionalValue");
      if (!(v > 0 && v <= kMaxSceneSpeed))
        rd.fail(field + ".trafficSignElement.additionalValue",
                "expected a speed limit in (0, " +
                    std::to_string(static_cast<long>(kMaxSceneSpeed)) + "] m/s");
      out[id] = v;
    }
  }
  return out;
}

// The lanelets an <intersection> leads into (its incomings' successors).
std::vector<std::int64_t> intersection_lanelets(const Reader& rd, const XMLElement* root) {
  std::vector<std::int64_t> out;
  for (const XMLElement* x = root->FirstChildElement("intersection"); x;
       x = x->NextSiblingElement("intersection")) {
    const std::string field = "intersection[id=" + std::to_string(rd.id(x, "intersection")) + "]";
    for (const XMLElement* in = x->FirstChildElement("incoming"); in;
         in = in->NextSiblingElement("incoming")) {
      for (const char* name : {"successorsRight", "successorsStraight", "successorsLeft"}) {
        for (std::int64_t r : refs_of(rd, in, name, field + ".incoming")) out.push_back(r);
      }
    }
  }
  return out;
}

// The planning problem's goal: its lanelets, or the centre of its first shape.
CrGoal read_goal(const Reader& rd, const XMLElement* root) {
  CrGoal goal;
  const XMLElement* problem = root->FirstChildElement("planningProblem");
  const XMLElement* state = problem ? problem->FirstChildElement("goalState") : nullptr;
  const XMLElement* pos = state ? state->FirstChildElement("position") : nullptr;
  if (!pos) return goal;
  const std::string field = "planningProblem.goalState.position";
  goal.lanelets = refs_of(rd, pos, "lanelet", field);
  for (const char* shape : {"rectangle", "circle"}) {
    if (const XMLElement* e = pos->FirstChildElement(shape)) {
      if (const XMLElement* c = e->FirstChildElement("center"))
        goal.point = rd.point(c, field + "." + shape + ".center");
      return goal;
    }
  }
  if (const XMLElement* poly = pos->FirstChildElement("polygon")) {
    Point2 sum{0, 0};
    int n = 0;
    for (const XMLElement* p = poly->FirstChildElement("point"); p;
         p = p->NextSiblingElement("point"), ++n) {
      const Point2 q = rd.point(p, field + ".polygon.point");
      sum.x += q.x;
      sum.y += q.y;
    }
    if (n > 0) goal.point = Point2{sum.x / n, sum.y / n};
  }
  return goal;
}

std::optional<CrLanelet::Adjacent> adjacent(const Reader& rd, const XMLElement* l, const char* name,
                                            const std::string& field) {
  const XMLElement* a = l->FirstChildElement(name);
  if (!a) return std::nullopt;
  const auto refs = refs_of(rd, l, name, field);
  const char* dir = a->Attribute("drivingDir");
  const std::string d = dir ? dir : "same";
  if (d != "same" && d != "opposite")
    rd.fail(field + "." + name + ".drivingDir", "expected \"same\" or \"opposite\"");
  return CrLanelet::Adjacent{refs.front(), d == "same"};
}

int add_map(const Reader& rd, const XMLElement* root, Scene& scene,
            std::map<std::string, int>& map_counts, ControlledElements& controlled,
            std::vector<CrLanelet>& road) {
  const std::map<std::int64_t, double> limits = speed_limit_signs(rd, root);
  std::map<std::string, std::int64_t> seen;
  auto add = [&](MapElementType type, std::vector<Point2> pts) -> std::int64_t {
    const bool shared = type != MapElementType::Crosswalk && type != MapElementType::LaneCenterline;
    if (shared) {
      const auto it = seen.find(line_key(pts));
      if (it != seen.end()) return it->second;
    }
    const auto id = static_cast<std::int64_t>(scene.map.size());
    if (shared) seen.emplace(line_key(pts), id);
    scene.map.push_back({id, type, std::move(pts)});
    ++map_counts[std::string(to_string(type))];
    return id;
  };
  auto light_refs = [&](const XMLElement* e, const std::string& field) {
    std::vector<std::int64_t> refs;
    for (const XMLElement* r = e ? e->FirstChildElement("trafficLightRef") : nullptr; r;
         r = r->NextSiblingElement("trafficLightRef")) {
      const char* text = r->Attribute("ref");
      char* end = nullptr;
      const long long v = text ? std::strtoll(text, &end, 10) : 0;
      if (!text || end == text || *end != '\0')
        rd.fail(field + ".trafficLightRef.ref", "expected an integer attribute");
      refs.push_back(v);
    }
    return refs;
  };
  int lanelets = 0;
  for (const XMLElement* l = root->FirstChildElement("lanelet"); l;
       l = l->NextSiblingElement("lanelet"), ++lanelets) {
    const std::string field = "lanelet[id=" + std::to_string(rd.id(l, "lanelet")) + "]";
    const auto left = rd.bound(l, "leftBound", field);
    const auto right = rd.bound(l, "rightBound", field);
    const XMLElement* type = l->FirstChildElement("laneletType");
    if (type && type->GetText() && std::string(type->GetText()) == "crosswalk") {
      std::vector<Point2> poly = left;
      poly.insert(poly.end(), right.rbegin(), right.rend());
      add(MapElementType::Crosswalk, poly);
      continue;
    }
    CrLanelet lanelet;
    lanelet.id = rd.id(l, "lanelet");
    lanelet.left = left;
    lanelet.right = right;
    lanelet.centre = centre_line(left, right);
    lanelet.successors = refs_of(rd, l, "successor", field);
    lanelet.predecessors = refs_of(rd, l, "predecessor", field);
    lanelet.left_adjacent = adjacent(rd, l, "adjacentLeft", field);
    lanelet.right_adjacent = adjacent(rd, l, "adjacentRight", field);
    for (std::int64_t sign : refs_of(rd, l, "trafficSignRef", field)) {
      if (const auto it = limits.find(sign); it != limits.end()) lanelet.speed_limit = it->second;
    }
    road.push_back(lanelet);
    const std::int64_t centre = add(MapElementType::LaneCenterline, lanelet.centre);
    std::vector<std::int64_t> lights = light_refs(l, field);
    std::int64_t controlled_element = centre;
    add(l->FirstChildElement("adjacentLeft") ? MapElementType::LaneDivider
                                             : MapElementType::RoadBoundary,
        left);
    add(l->FirstChildElement("adjacentRight") ? MapElementType::LaneDivider
                                              : MapElementType::RoadBoundary,
        right);
    if (const XMLElement* stop = l->FirstChildElement("stopLine")) {
      std::vector<Point2> pts;
      for (const XMLElement* p = stop->FirstChildElement("point"); p;
           p = p->NextSiblingElement("point"))
        pts.push_back(rd.point(p, field + ".stopLine.point"));
      if (pts.size() >= 2) controlled_element = add(MapElementType::StopLine, pts);
      for (std::int64_t ref : light_refs(stop, field + ".stopLine")) lights.push_back(ref);
    }
    road.back().lights = lights;
    for (std::int64_t light : lights) {
      auto& elements = controlled[light];
      if (std::find(elements.begin(), elements.end(), controlled_element) == elements.end())
        elements.push_back(controlled_element);
    }
  }
  return lanelets;
}

// One traffic light's cycle: (duration in time steps, state) in order, and its offset.
struct LightCycle {
  std::vector<std::pair<long, std::optional<SignalState>>> phases;
  long offset = 0, total = 0;
  // commonroad-io's rule: the phase at (step - offset) modulo the cycle.
  std::optional<SignalState> at(long step) const {
    long t = ((step - offset) % total + total) % total;
    for (const auto& [duration, state] : phases) {
      if (t < duration) return state;
      t -= duration;
    }
    return std::nullopt;
  }
};

LightCycle read_cycle(const Reader& rd, const XMLElement* light, const std::string& field) {
  LightCycle c;
  const XMLElement* cycle = rd.child(light, "cycle", field);
  int i = 0;
  for (const XMLElement* e = cycle->FirstChildElement("cycleElement"); e;
       e = e->NextSiblingElement("cycleElement"), ++i) {
    const std::string f = field + ".cycle.cycleElement[" + std::to_string(i) + "]";
    const double d = rd.number(rd.child(e, "duration", f), f + ".duration");
    if (!(d >= 1 && d <= kMaxTimeStep) || std::abs(d - std::round(d)) > 1e-6)
      rd.fail(f + ".duration", "expected a whole number of time steps in [1, 1e7]");
    const XMLElement* colour = rd.child(e, "color", f);
    const std::string name = colour->GetText() ? colour->GetText() : "";
    std::optional<SignalState> state;
    if (name == "red" || name == "redYellow") {
      state = SignalState::Red;  // red-yellow: still stop, green is next
    } else if (name == "yellow") {
      state = SignalState::Yellow;
    } else if (name == "green") {
      state = SignalState::Green;
    } else if (name != "inactive") {
      rd.fail(f + ".color", "unknown colour '" + printable(name, 40) +
                                "' (expected red, redYellow, yellow, green or inactive)");
    }
    c.phases.push_back({std::lround(d), state});
    c.total += std::lround(d);
  }
  if (c.phases.empty()) rd.fail(field + ".cycle", "expected at least one <cycleElement>");
  if (const XMLElement* off = cycle->FirstChildElement("timeOffset")) {
    const double v = rd.number(off, field + ".cycle.timeOffset");
    if (!(std::abs(v) <= kMaxTimeStep) || std::abs(v - std::round(v)) > 1e-6)
      rd.fail(field + ".cycle.timeOffset", "expected a whole number of time steps");
    c.offset = std::lround(v);
  }
  return c;
}

// Each active traffic light's state at every frame, on the elements it controls; returns how many
// lights were imported.
int add_signals(const Reader& rd, const XMLElement* root, Scene& scene, long first_step, double dt,
                const ControlledElements& controlled, std::map<std::string, int>& dropped) {
  int imported = 0;
  for (const XMLElement* l = root->FirstChildElement("trafficLight"); l;
       l = l->NextSiblingElement("trafficLight")) {
    const std::int64_t id = rd.id(l, "trafficLight");
    const std::string field = "trafficLight[id=" + std::to_string(id) + "]";
    const XMLElement* active = l->FirstChildElement("active");
    if (active && active->GetText() && std::string(active->GetText()) == "false") {
      ++dropped["inactive traffic lights"];
      continue;
    }
    const auto it = controlled.find(id);
    if (it == controlled.end()) {
      ++dropped["traffic lights no lanelet refers to"];
      continue;
    }
    const LightCycle cycle = read_cycle(rd, l, field);
    for (Frame& f : scene.frames) {
      const long step = first_step + std::lround(f.timestamp / dt);
      const auto state = cycle.at(step);
      if (!state) continue;
      for (std::int64_t element : it->second) {
        if (!f.find_signal(element)) f.signals.push_back({element, *state});
      }
    }
    ++imported;
  }
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "trafficSign" || tag == "intersection")
      ++dropped[tag + " elements (not in the scene format)"];
  }
  return imported;
}

}  // namespace

Scene import_commonroad_xml(std::string_view xml, const std::string& path,
                            const CommonRoadOptions& o, ImportReport& report) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw LoadError(path, "", std::string("not well-formed XML: ") + doc.ErrorStr());
  const Reader rd(path);
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "commonRoad")
    rd.fail("root", "expected a <commonRoad> element");
  const double dt = root->DoubleAttribute("timeStepSize", 0.0);
  if (!(dt > 0 && std::isfinite(dt))) rd.fail("commonRoad.timeStepSize", "missing or not > 0");
  const double ratio = o.period / dt;
  const long stride = std::lround(ratio);
  if (stride < 1 || std::abs(ratio - stride) > 1e-6 * std::max(1.0, ratio)) {
    rd.fail("commonRoad.timeStepSize", "the period " + std::to_string(o.period) +
                                           " s is not a multiple of the time step " +
                                           std::to_string(dt) + " s");
  }
  std::map<std::string, int> dropped, per_class, map_counts;
  std::vector<Obstacle> obstacles = read_obstacles(rd, root, dropped);
  const EgoTrack ego = choose_ego(rd, root, o, obstacles);

  Scene scene;
  const char* bench = root->Attribute("benchmarkID");
  scene.name = bench ? bench : std::filesystem::path(path).stem().string();
  for (char& c : scene.name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  scene.description = "Imported from CommonRoad (" + scene.name + ")";
  scene.source = "CommonRoad import";
  scene.period = o.period;
  scene.future_steps = o.future_steps;
  scene.ego_size = ego.size;
  std::set<std::int64_t> used;
  add_frames(scene, ego, obstacles, stride, dt, o, dropped, per_class, used);
  ControlledElements controlled;
  std::vector<CrLanelet> road;
  const int lanelets = add_map(rd, root, scene, map_counts, controlled, road);
  // The planning problem's goal is its own ego's, not that of an obstacle chosen with --ego.
  const CrGoal goal = o.ego_obstacle ? CrGoal{} : read_goal(rd, root);
  const std::string road_line =
      add_commonroad_road(scene, road, intersection_lanelets(rd, root), goal);
  // A light also names the lanes it controls: the driving score's red lanes.
  for (std::size_t i = 0; i < road.size() && i < scene.lanes.size(); ++i) {
    for (std::int64_t light : road[i].lights) controlled[light].push_back(scene.lanes[i].id);
  }
  const int lights =
      add_signals(rd, root, scene, ego.track.begin()->first, dt, controlled, dropped);

  nlohmann::ordered_json prov;
  prov["importer"] = "gwdebug import (CommonRoad)";
  prov["source_file"] = std::filesystem::path(path).filename().string();
  prov["commonroad_version"] =
      root->Attribute("commonRoadVersion") ? root->Attribute("commonRoadVersion") : "";
  prov["time_step_seconds"] = dt;
  prov["stride"] = stride;
  prov["ego"] = ego.source;
  scene.provenance = prov.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  validate_scene(scene, path);

  report.lines.push_back(std::filesystem::path(path).filename().string() + " -> " + scene.name +
                         ": " + std::to_string(scene.frames.size()) + " frame(s) at " +
                         std::to_string(o.period).substr(0, 4) + " s (every " +
                         std::to_string(stride) + " steps of " + std::to_string(dt).substr(0, 4) +
                         " s), ego from the " + ego.source);
  if (!ego.size_known) {
    report.lines.push_back(
        "  the ego has no recorded track in this file: one frame (its initial state), no ground "
        "truth for it, nuScenes ego size (choose a recorded vehicle with --ego ID)");
  }
  report.lines.push_back("  " + std::to_string(used.size()) +
                         " obstacles: " + join_counts(per_class));
  report.lines.push_back("  " + std::to_string(scene.map.size()) + " map elements from " +
                         std::to_string(lanelets) + " lanelets: " + join_counts(map_counts));
  report.lines.push_back(road_line);
  if (lights > 0) {
    report.lines.push_back("  " + std::to_string(lights) +
                           " traffic lights, their cycles as per-frame states on the stop lines "
                           "(or lanes) that refer to them");
  }
  report.lines.push_back("  dropped: " +
                         (dropped.empty() ? std::string("nothing") : join_counts(dropped)));
  return scene;
}

Scene CommonRoadImporter::import_file(const std::string& path, const ImportOptions& o,
                                      ImportReport& report) const {
  CommonRoadOptions co;
  co.period = o.period;
  co.future_steps = o.future_steps;
  co.ego_obstacle = o.ego_agent;
  return import_commonroad(path, co, report);
}

Scene import_commonroad(const std::string& path, const CommonRoadOptions& o, ImportReport& report) {
  return reading_file(path, [&] {
    return import_commonroad_xml(FileBytes::read(path, kMaxJsonFileBytes)->text(), path, o, report);
  });
}

}  // namespace gw::import
