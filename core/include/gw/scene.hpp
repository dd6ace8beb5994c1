#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gw/safetensors.hpp"

namespace gw {

// 2 adds the drivable area, the lane graph and the route (all optional); 1 still reads.
inline constexpr int kSceneFormatVersion = 2;
inline constexpr int kOldestSceneFormatVersion = 1;

enum class AgentClass {
  Car,
  Truck,
  Bus,
  Trailer,
  ConstructionVehicle,
  Bicycle,
  Motorcycle,
  Pedestrian,
  Barrier,
  TrafficCone,
  Other
};
inline constexpr int kAgentClassCount = 11;

// barrier, traffic_cone and other: objects that do not move (the metric's static collisions, what
// ignore-static leaves out of ECIG).
inline bool is_static_class(AgentClass c) {
  return c == AgentClass::Barrier || c == AgentClass::TrafficCone || c == AgentClass::Other;
}

enum class Command { Left, Straight, Right };

enum class MapElementType { LaneCenterline, LaneDivider, RoadBoundary, Crosswalk, StopLine };
inline constexpr int kMapElementTypeCount = 5;

// A traffic light's state as the recording saw it (unknown: a signal whose state was not seen).
enum class SignalState { Red, Yellow, Green, Unknown };
inline constexpr int kSignalStateCount = 4;

std::string_view to_string(AgentClass c);
std::string_view to_string(Command c);
std::string_view to_string(MapElementType t);
std::optional<AgentClass> parse_agent_class(std::string_view s);
std::optional<Command> parse_command(std::string_view s);
std::optional<MapElementType> parse_map_element_type(std::string_view s);
std::string_view to_string(SignalState s);
std::optional<SignalState> parse_signal_state(std::string_view s);

struct Point2 {
  double x = 0, y = 0;
  bool operator==(const Point2&) const = default;
};

// Position and heading in the scene-fixed frame (metres, radians, counter-clockwise from +x).
struct Pose {
  double x = 0, y = 0, yaw = 0;
  bool operator==(const Pose&) const = default;
};

struct BoxSize {
  double length = 0, width = 0, height = 0;
  bool operator==(const BoxSize&) const = default;
};

struct AgentState {
  std::int64_t id = 0;  // stable track id across frames
  AgentClass cls = AgentClass::Car;
  BoxSize size;
  Pose pose;
  double vx = 0, vy = 0;        // scene frame, m/s
  std::optional<double> score;  // detection score in [0, 1] when the agents are detections
  std::vector<Pose> future;     // up to Scene::future_steps poses at t + k·period, k = 1..
  bool operator==(const AgentState&) const = default;
};

struct EgoState {
  Pose pose;
  double vx = 0, vy = 0;     // scene frame, m/s
  double ax = 0, ay = 0;     // scene frame, m/s²
  std::vector<Pose> future;  // ground truth; fewer than future_steps near the end of a recording
  bool operator==(const EgoState&) const = default;
};

// The state of the light controlling one stop line or lane (a map element) in one frame.
struct Signal {
  std::int64_t map_id = 0;
  SignalState state = SignalState::Unknown;
  bool operator==(const Signal&) const = default;
};

struct Frame {
  double timestamp = 0;  // seconds
  Command command = Command::Straight;
  EgoState ego;
  std::vector<AgentState> agents;
  std::vector<Signal> signals;  // traffic lights seen this frame; empty where none are
  bool operator==(const Frame&) const = default;

  const AgentState* find_agent(std::int64_t id) const;
  const Signal* find_signal(std::int64_t map_id) const;
};

struct MapElement {
  std::int64_t id = 0;
  MapElementType type = MapElementType::LaneCenterline;
  std::vector<Point2> points;  // polyline; crosswalks are closed polygons (last point != first)
  bool operator==(const MapElement&) const = default;
};

// What a drivable-area polygon is (NAVSIM's drivable layers: roadblock, intersection, car park).
enum class AreaKind { Road, Intersection, CarPark };
std::string_view to_string(AreaKind k);
std::optional<AreaKind> parse_area_kind(std::string_view s);

// A polygon where the ego may drive. The area is the union of these; its rings are simple (last
// point != first) and may overlap each other.
struct DrivableArea {
  std::int64_t id = 0;
  AreaKind kind = AreaKind::Road;
  std::vector<Point2> polygon;
  bool operator==(const DrivableArea&) const = default;
};

// A lane's neighbour beside it, and whether traffic there goes the same way.
struct LaneNeighbour {
  std::int64_t id = 0;
  bool same_direction = true;
  bool operator==(const LaneNeighbour&) const = default;
};

// One lane of the lane graph: its centerline in the driving direction, its boundaries where known,
// its surface (the ring between the boundaries where not given), the lanes it leads to and comes
// from, its neighbours, whether it lies in an intersection (a connector), and its speed limit.
struct Lane {
  std::int64_t id = 0;
  std::vector<Point2> centerline;                     // >= 2 points, in the driving direction
  std::vector<Point2> left_boundary, right_boundary;  // may be empty
  std::vector<Point2> polygon;                        // may be empty: then from the boundaries
  std::vector<std::int64_t> successors, predecessors;
  std::optional<LaneNeighbour> left, right;
  bool intersection = false;
  std::optional<double> speed_limit;  // m/s
  bool operator==(const Lane&) const = default;
};

// Names of the optional per-frame tensors recorded from a user's model, and their shapes.
// N = agents in the frame (row i is frame.agents[i]), C, M, M_ego, P, T consistent across frames.
namespace tensor_names {
inline constexpr std::string_view kInstanceFeatures = "instance_features";  // [N, C]
inline constexpr std::string_view kMotionQueries = "motion_queries";        // [N, M, C]
inline constexpr std::string_view kPlanningQueries = "planning_queries";    // [M_ego, C]
inline constexpr std::string_view kEgoFeature = "ego_feature";              // [C]
inline constexpr std::string_view kMapEmbedding = "map_embedding";          // [P, C]
inline constexpr std::string_view kRecordedPlan = "recorded.plan";          // [M_ego, T, 2]
inline constexpr std::string_view kRecordedPlanConfidence = "recorded.plan_confidence";  // [M_ego]
inline constexpr std::string_view kRecordedAttention = "recorded.attention";    // [M_ego, N]
inline constexpr std::string_view kRecordedAlpha = "recorded.alpha";            // [N, M]
inline constexpr std::string_view kRecordedNeighbours = "recorded.neighbours";  // [K] rows, -1 pad
inline constexpr std::string_view kRecordedAttentionHeads =
    "recorded.attention_heads";  // [H, M_ego, K]
inline constexpr std::string_view kRecordedWorldState =
    "recorded.world_state";                                               // [S + 1, N + 1, C_w]
inline constexpr std::string_view kRecordedMotions = "recorded.motions";  // [N, M, T_m, 2]
inline constexpr std::string_view kRecordedMotionConfidence =
    "recorded.motion_confidence";  // [N, M]
}  // namespace tensor_names

// Full name of a per-frame tensor inside the safetensors part: "frames.<index>.<name>".
std::string frame_tensor_name(std::size_t frame, std::string_view name);

struct Scene {
  int version = kSceneFormatVersion;
  std::string name;
  std::string description;
  double period = 0.5;    // seconds between frames
  int future_steps = 12;  // T: ground-truth future length (6 s at 2 Hz)
  BoxSize ego_size{4.084, 1.85, 1.56};
  std::string source;      // free text: "generator", "scenarionet:nuscenes", ...
  std::string provenance;  // compact JSON text describing how the scene was made (may be empty)
  std::vector<MapElement> map;
  // Version 2: where the ego may drive, the lane graph and the lanes the ego is meant to follow
  // (in order). Empty in scenes that do not know them: the driving score then says "n/a".
  std::vector<DrivableArea> drivable_area;
  std::vector<Lane> lanes;
  std::vector<std::int64_t> route;
  std::vector<Frame> frames;

  const Lane* find_lane(std::int64_t id) const;

  // Present when the scene has a tensor part; views stay valid while the scene lives.
  std::shared_ptr<const SafeTensorsFile> tensors;
  std::string json_path;  // where it was loaded from (empty for a scene built in memory)

  const TensorView* frame_tensor(std::size_t frame, std::string_view name) const;
  bool same_content(const Scene& other) const;  // everything but paths and tensors
};

}  // namespace gw
