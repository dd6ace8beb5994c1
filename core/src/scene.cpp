#include "gw/scene.hpp"

#include <array>

namespace gw {

namespace {

constexpr std::array<std::string_view, kAgentClassCount> kClassNames = {
    "car",     "truck",      "bus",        "trailer", "construction_vehicle",
    "bicycle", "motorcycle", "pedestrian", "barrier", "traffic_cone",
    "other"};
constexpr std::array<std::string_view, 3> kCommandNames = {"left", "straight", "right"};
constexpr std::array<std::string_view, kMapElementTypeCount> kMapTypeNames = {
    "lane_centerline", "lane_divider", "road_boundary", "crosswalk", "stop_line"};
constexpr std::array<std::string_view, kSignalStateCount> kSignalNames = {"red", "yellow", "green",
                                                                          "unknown"};
constexpr std::array<std::string_view, 3> kAreaKindNames = {"road", "intersection", "car_park"};

template <typename E, std::size_t N>
std::optional<E> parse_from(const std::array<std::string_view, N>& names, std::string_view s) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == s) return static_cast<E>(i);
  }
  return std::nullopt;
}

}  // namespace

std::string_view to_string(AgentClass c) {
  return kClassNames[static_cast<int>(c)];
}
std::string_view to_string(Command c) {
  return kCommandNames[static_cast<int>(c)];
}
std::string_view to_string(MapElementType t) {
  return kMapTypeNames[static_cast<int>(t)];
}

std::optional<AgentClass> parse_agent_class(std::string_view s) {
  return parse_from<AgentClass>(kClassNames, s);
}
std::optional<Command> parse_command(std::string_view s) {
  return parse_from<Command>(kCommandNames, s);
}
std::optional<MapElementType> parse_map_element_type(std::string_view s) {
  return parse_from<MapElementType>(kMapTypeNames, s);
}

std::string_view to_string(AreaKind k) {
  return kAreaKindNames[static_cast<int>(k)];
}
std::optional<AreaKind> parse_area_kind(std::string_view s) {
  return parse_from<AreaKind>(kAreaKindNames, s);
}

const Lane* Scene::find_lane(std::int64_t id) const {
  for (const Lane& l : lanes) {
    if (l.id == id) return &l;
  }
  return nullptr;
}

std::string_view to_string(SignalState s) {
  return kSignalNames[static_cast<int>(s)];
}
std::optional<SignalState> parse_signal_state(std::string_view s) {
  return parse_from<SignalState>(kSignalNames, s);
}

const Signal* Frame::find_signal(std::int64_t map_id) const {
  for (const auto& s : signals) {
    if (s.map_id == map_id) return &s;
  }
  return nullptr;
}

const AgentState* Frame::find_agent(std::int64_t id) const {
  for (const auto& a : agents) {
    if (a.id == id) return &a;
  }
  return nullptr;
}

std::string frame_tensor_name(std::size_t frame, std::string_view name) {
  return "frames." + std::to_string(frame) + "." + std::string(name);
}

const TensorView* Scene::frame_tensor(std::size_t frame, std::string_view name) const {
  if (!tensors) return nullptr;
  return tensors->find(frame_tensor_name(frame, name));
}

bool Scene::same_content(const Scene& o) const {
  return version == o.version && name == o.name && description == o.description &&
         period == o.period && future_steps == o.future_steps && ego_size == o.ego_size &&
         source == o.source && provenance == o.provenance && map == o.map &&
         drivable_area == o.drivable_area && lanes == o.lanes && route == o.route &&
         frames == o.frames;
}

}  // namespace gw
