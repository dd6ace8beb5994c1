#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "gw/model/model_schema.hpp"  // generated from python/graphworld/model_schema.json
#include "gw/scene.hpp"
#include "gw/settings/settings_schema.hpp"  // generated from python/gwscene/settings_schema.json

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

struct ModelConfig {
  Architecture arch;
  InferenceSettings defaults;  // the settings the table marks from_weights, from the file
};

// Parses the "config" JSON of a weight file's metadata against the schema: every field in range,
// the required ones present, no unknown ones; throws LoadError(file, "__metadata__.config.KEY",
// ...).
ModelConfig parse_model_config(const std::string& json_text, const std::string& file);

}  // namespace gw::model
