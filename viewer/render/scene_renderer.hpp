#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gw/debug/session.hpp"
#include "render/geometry_batch.hpp"
#include "render/mesh_library.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// A text label at a world point, drawn by the scene view over the picture.
struct SceneLabel {
  Eigen::Vector3f world;
  std::string text;
  Rgba colour;
};

// Per-agent role in the current replan, for colours and the inspector.
enum class AgentRole { Other, Candidate, Neighbour, Excluded };
AgentRole agent_role(const debug::Session& s, std::int64_t id);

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
  void add_history(const debug::Session& s);
  void add_ground_truth(const debug::Session& s);
  void add_ecig_overlay(const debug::Session& s, const ViewState& v,
                        std::vector<SceneLabel>& labels);
  void add_predictions(const debug::Session& s, const ViewState& v);
  void add_agents(const debug::Session& s, const ViewState& v, std::vector<SceneLabel>& labels);

  GeometryBatch ground_, solids_, overlay_;
  bool chase_ = false;
  const MeshLibrary* meshes_ = nullptr;
};

}  // namespace gw::viewer
