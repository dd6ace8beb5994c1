#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "gw/model/model_schema.hpp"  // generated from python/graphworld/model_schema.json
#include "gw/scene.hpp"

namespace gw::model {

inline constexpr int kStateDim = schema::kStateDim;
inline constexpr int kNumClasses = schema::kNumClasses;
inline constexpr int kNumMapTypes = schema::kNumMapTypes;
inline constexpr int kNumCommands = schema::kNumCommands;
inline constexpr int kNumSignalStates = schema::kNumSignalStates;
static_assert(kNumSignalStates == kSignalStateCount, "the schema and gw::SignalState disagree");
// Input and output scales of the reference, applied as a float multiply by the inverse.
inline constexpr float kInvPosScale = static_cast<float>(1.0 / schema::kPosScale);
inline constexpr float kInvVelScale = static_cast<float>(1.0 / schema::kVelScale);
inline constexpr float kTrajScale = static_cast<float>(schema::kTrajScale);
inline constexpr float kSizeScale = static_cast<float>(schema::kSizeScale);

enum class Solver { Euler, Heun };
enum class NeighbourStrategy { Radius, Nearest };
enum class GraphStructure { Star, Full };

constexpr std::string_view to_string(Solver s) {
  return s == Solver::Euler ? "euler" : "heun";
}
constexpr std::string_view to_string(NeighbourStrategy s) {
  return s == NeighbourStrategy::Radius ? "radius" : "nearest";
}
constexpr std::string_view to_string(GraphStructure g) {
  return g == GraphStructure::Star ? "star" : "full";
}
constexpr std::optional<Solver> parse_solver(std::string_view s) {
  if (s == "euler") return Solver::Euler;
  if (s == "heun") return Solver::Heun;
  return std::nullopt;
}
constexpr std::optional<NeighbourStrategy> parse_strategy(std::string_view s) {
  if (s == "radius") return NeighbourStrategy::Radius;
  if (s == "nearest") return NeighbourStrategy::Nearest;
  return std::nullopt;
}
constexpr std::optional<GraphStructure> parse_graph(std::string_view s) {
  if (s == "star") return GraphStructure::Star;
  if (s == "full") return GraphStructure::Full;
  return std::nullopt;
}

// Fixed by the weights. Fields, ranges and defaults: python/graphworld/model_schema.json.
struct Architecture {
  int C = schema::defaults::C, heads = schema::defaults::heads, M = schema::defaults::M,
      M_ego = schema::defaults::M_ego, T = schema::defaults::T, L = schema::defaults::L,
      map_points = schema::defaults::map_points;
  // Module ablations: without ECIG the ego queries attend to every agent (no radius, no K);
  // without WSCP the flow leaves W at W_cur and every alpha is 1.
  bool ecig = schema::defaults::ecig, wscp = schema::defaults::wscp;
  // Decoded trajectories are offsets from the constant-velocity extrapolation of the current
  // state (ego and agents), one point per step_seconds.
  bool velocity_prior = schema::defaults::velocity_prior;
  float step_seconds = schema::defaults::step_seconds;
  // Plan selection: plans are offsets from fixed anchors (heads.plan_anchors), and the planning
  // queries attend to the alpha-weighted motion queries (heads.plan_motion_attn).
  bool plan_anchors = schema::defaults::plan_anchors;
  bool plan_attends_motion = schema::defaults::plan_attends_motion;
  // The plan confidences come from their own MLP (heads.plan_score), not heads.plan's column 0.
  bool plan_score_head = schema::defaults::plan_score_head;
  // Map points also carry their element's one-hot traffic-light state (kNumSignalStates inputs).
  bool map_signals = schema::defaults::map_signals;
  int map_input_width() const { return 2 + kNumMapTypes + (map_signals ? kNumSignalStates : 0); }
};

// Changeable between replans without reloading.
struct InferenceSettings {
  int K = schema::defaults::K;
  float tau = schema::defaults::tau;
  int S = schema::defaults::S;
  Solver solver = parse_solver(schema::defaults::solver).value();
  NeighbourStrategy strategy = parse_strategy(schema::defaults::strategy).value();
  GraphStructure graph = parse_graph(schema::defaults::graph).value();
  std::set<std::int64_t> excluded;  // track ids treated as absent (counterfactual)
  // Static clutter (barrier, traffic_cone, other) never takes a neighbour slot: on real scenes it
  // can fill most of K. Not a weight-file default: models are trained with every class.
  bool ignore_static = false;
  // Detections scoring below this never take a neighbour slot (agents without a score count as
  // 1). 0 keeps every detection, as the models are trained.
  float min_score = 0.0f;

  bool operator==(const InferenceSettings&) const = default;
  // Empty when valid, else what is wrong ("K must be in [1, 256]").
  std::string problem() const;
};

struct ModelConfig {
  Architecture arch;
  InferenceSettings defaults;
};

// Parses the "config" JSON of a weight file's metadata against the schema: every field in range,
// the required ones present, no unknown ones; throws LoadError(file, "__metadata__.config.KEY",
// ...).
ModelConfig parse_model_config(const std::string& json_text, const std::string& file);

}  // namespace gw::model
