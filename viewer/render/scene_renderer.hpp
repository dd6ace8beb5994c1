#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "gw/debug/session.hpp"
#include "render/geometry_batch.hpp"
#include "render/mesh_library.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Which labels win where they would overlap (lower first); the first three are always drawn.
namespace label_priority {
inline constexpr int kEgo = 0, kCollision = 1, kInspected = 2, kAlways = 3;
inline constexpr int kNeighbour = 3, kEdge = 4, kOther = 5;
}  // namespace label_priority

// A text label at a world point, drawn by the scene view over the picture (place_labels keeps
// them apart).
struct SceneLabel {
  Eigen::Vector3f world;
  std::string text;
  Rgba colour;
  int priority = label_priority::kOther;
};

// The role of agent `id` in the shown plan (debug::AgentFrameRole, Absent when not in the frame).
debug::AgentFrameRole agent_role(const debug::Session& s, std::int64_t id);
// The colour that marks an agent's role in the scene, the Inspector and the tables (nullopt: not
// marked): neighbours, candidates K trimmed, and agents you or the minimum score left out (static
// clutter that ignore static leaves out is drawn as clutter).
std::optional<Rgba> role_colour(debug::AgentFrameRole role, const AgentState& agent,
                                const model::InferenceSettings& settings);

// The collision the scene draws: the Collisions panel's chosen row, else the first counted one;
// nullptr when the plan collides with nothing.
const metrics::PlanCollision* shown_collision(const debug::Session& s, const ViewState& v);

// Attention weight each slot's neighbour receives under the view's head/query choice: [K].
std::vector<float> edge_weights(const debug::Session& s, const ViewState& v);

// Draws map, agents, trails, futures, predicted modes, plans and the ECIG overlay of the
// session's current frame into the bound framebuffer.
class SceneRenderer {
 public:
  void render(const debug::Session& s, const ViewState& v, int width, int height,
              std::vector<SceneLabel>& labels);
  void set_meshes(const MeshLibrary* meshes) { meshes_ = meshes; }

 private:
  void add_map(const Scene& scene);
  // The drivable area (filled, triangulated once per scene) and the route's lanes as a band.
  void add_road(const std::shared_ptr<const Scene>& scene);
  // The driving score's tracked plan and the reason the Driving score panel points at.
  // A closed-loop run: the logged ego as a ghost where the log had it, joined to the ego.
  void add_logged_ego(const debug::Session& s, std::vector<SceneLabel>& labels);
  void add_driving_score(const debug::Session& s, const ViewState& v,
                         std::vector<SceneLabel>& labels);
  void add_signals(const debug::Session& s, std::vector<SceneLabel>& labels);
  void add_history(const debug::Session& s);
  void add_ground_truth(const debug::Session& s);
  void add_ecig_overlay(const debug::Session& s, const ViewState& v,
                        std::vector<SceneLabel>& labels);
  void add_predictions(const debug::Session& s, const ViewState& v);
  void add_agents(const debug::Session& s, const ViewState& v, std::vector<SceneLabel>& labels);
  // Every mode by confidence, the chosen one thick with its step dots (world coordinates).
  void add_plan_modes(const std::vector<std::vector<Eigen::Vector2f>>& modes,
                      const std::vector<float>& confidence, int chosen_mode);
  void add_collision(const debug::Session& s, const ViewState& v, std::vector<SceneLabel>& labels);

  // A crowd costs what its nearest few do: the kDetailedAgents nearest the camera's centre are
  // drawn with their meshes, the rest as flat boxes, and only the kLabelledAgents nearest get a
  // label (the neighbours and the inspected agent always do). Agents out of view are skipped.
  static constexpr std::size_t kDetailedAgents = 300;
  static constexpr std::size_t kLabelledAgents = 120;
  static std::vector<std::size_t> nearness_rank(const Frame& f, const Eigen::Vector2f& centre);
  bool in_view(const Eigen::Vector2f& p, float reach) const;

  GeometryBatch ground_, solids_, overlay_;
  // Held, not only compared: a later scene allocated at a freed one's address must not reuse its
  // triangles (gwdebug check renders many scenes in one process).
  std::shared_ptr<const Scene> road_scene_;
  std::vector<Eigen::Vector2f> area_triangles_;
  Eigen::Vector2f view_lo_{0, 0}, view_hi_{0, 0};
  bool chase_ = false;
  const MeshLibrary* meshes_ = nullptr;
};

}  // namespace gw::viewer
