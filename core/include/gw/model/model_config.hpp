#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace gw::model {

inline constexpr int kStateDim = 7;  // x, y, cos yaw, sin yaw, vx, vy, valid (ego frame)
inline constexpr int kNumClasses = 11;
inline constexpr int kNumMapTypes = 5;
inline constexpr int kNumCommands = 3;
// Input and output scales of the reference (python/graphworld/config.py), applied as a float
// multiply by the inverse.
inline constexpr float kInvPosScale = static_cast<float>(1.0 / 20.0);
inline constexpr float kInvVelScale = static_cast<float>(1.0 / 10.0);
inline constexpr float kTrajScale = 10.0f;
inline constexpr float kSizeScale = 0.2f;

enum class Solver { Euler, Heun };
enum class NeighbourStrategy { Radius, Nearest };
enum class GraphStructure { Star, Full };

std::string_view to_string(Solver s);
std::string_view to_string(NeighbourStrategy s);
std::string_view to_string(GraphStructure g);
std::optional<Solver> parse_solver(std::string_view s);
std::optional<NeighbourStrategy> parse_strategy(std::string_view s);
std::optional<GraphStructure> parse_graph(std::string_view s);

// Fixed by the weights.
struct Architecture {
  int C = 64, heads = 4, M = 6, M_ego = 6, T = 12, L = 4, map_points = 10;
  // Module ablations: without ECIG the ego queries attend to every agent (no radius, no K);
  // without WSCP the flow leaves W at W_cur and every alpha is 1.
  bool ecig = true, wscp = true;
  // Decoded trajectories are offsets from the constant-velocity extrapolation of the current
  // state (ego and agents), one point per step_seconds.
  bool velocity_prior = false;
  float step_seconds = 0.5f;
};

// Changeable between replans without reloading.
struct InferenceSettings {
  int K = 8;
  float tau = 10.0f;
  int S = 2;
  Solver solver = Solver::Euler;
  NeighbourStrategy strategy = NeighbourStrategy::Radius;
  GraphStructure graph = GraphStructure::Star;
  std::set<std::int64_t> excluded;  // track ids treated as absent (counterfactual)

  bool operator==(const InferenceSettings&) const = default;
  // Empty when valid, else what is wrong ("K must be in [1, 256]").
  std::string problem() const;
};

struct ModelConfig {
  Architecture arch;
  InferenceSettings defaults;
};

// Parses the "config" JSON of a weight file's metadata; throws LoadError(file, "config...", ...).
ModelConfig parse_model_config(const std::string& json_text, const std::string& file);

}  // namespace gw::model
